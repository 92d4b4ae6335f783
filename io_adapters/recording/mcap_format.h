#pragma once
// MCAP container facts (mcap.dev/spec, format version 0): the magic at both ends of a
// file, the record opcodes, and little-endian field encoding. A record is opcode (uint8),
// content length (uint64) and content; strings and byte arrays carry a uint32 length,
// maps a uint32 byte length, a chunk's records a uint64 length.

#include <zlib.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace evtol::recording {

inline constexpr std::uint8_t kMcapMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

// MCAP's CRCs (data section, chunk, summary) are CRC-32/ISO-HDLC, the CRC zlib's crc32()
// computes: `crc` runs on over n more bytes (0 to start). n = 0 leaves it as it is (zlib
// answers a null buffer with the initial value, which would restart a running CRC).
inline std::uint32_t mcap_crc32(std::uint32_t crc, const std::uint8_t* data, std::size_t n) {
  return n == 0 ? crc : static_cast<std::uint32_t>(::crc32_z(crc, data, n));
}

enum class McapOp : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// Appends little-endian fields to a byte buffer.
class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    out_.insert(out_.end(), s.begin(), s.end());
  }
  void raw(const std::uint8_t* p, std::size_t n) { out_.insert(out_.end(), p, p + n); }
  // A record: opcode, then a length patched by end_record().
  std::size_t begin_record(McapOp op) {
    u8(static_cast<std::uint8_t>(op));
    const std::size_t at = out_.size();
    u64(0);
    return at;
  }
  void end_record(std::size_t length_at) {
    const std::uint64_t n = out_.size() - length_at - 8;
    for (int i = 0; i < 8; ++i) out_[length_at + i] = static_cast<std::uint8_t>(n >> (8 * i));
  }
  // A uint32 byte-length prefix (maps, MessageIndex arrays) patched by end_prefixed().
  std::size_t begin_prefixed() {
    const std::size_t at = out_.size();
    u32(0);
    return at;
  }
  void end_prefixed(std::size_t at) {
    const std::uint32_t n = static_cast<std::uint32_t>(out_.size() - at - 4);
    for (int i = 0; i < 4; ++i) out_[at + i] = static_cast<std::uint8_t>(n >> (8 * i));
  }

 private:
  void le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::uint8_t>& out_;
};

}  // namespace evtol::recording
