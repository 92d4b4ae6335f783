#pragma once
// MAVLink v2 framing (mavlink.io "Packet serialization"): encoder with payload
// truncation (trailing zero bytes dropped, at least one kept) and a byte-stream parser
// that checks the CRC-16/MCRF4XX over header and payload plus the message's CRC_EXTRA,
// zero-fills truncated payloads, skips a signature (incompat flag 0x01) and
// resynchronises after noise or a bad frame. MAVLink v1 frames (0xFE) are skipped and
// counted. Signing itself can come later.

#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <vector>

#include "io_adapters/mavlink/message.h"

namespace evtol::mavlink {

inline constexpr std::uint8_t kStxV2 = 0xFD;
inline constexpr std::uint8_t kIncompatSigned = 0x01;

struct FrameHeader {
  std::uint8_t sequence = 0, system_id = 0, component_id = 0;
  std::uint8_t incompat_flags = 0, compat_flags = 0;
  std::uint32_t message_id = 0;
  std::uint8_t payload_length = 0;  // on the wire (after truncation)
};

std::vector<std::uint8_t> encode_v2(const Message& m, std::uint8_t sequence, std::uint8_t system_id,
                                    std::uint8_t component_id);

struct ParsedFrame {
  FrameHeader header;
  Message message;
};

struct ParserStats {
  std::uint64_t frames = 0, crc_errors = 0, unknown_messages = 0, oversize_payloads = 0, v1_frames = 0,
                skipped_bytes = 0;
};

class Parser {
 public:
  // Feeds bytes; returns the frames completed by them, in order.
  std::vector<ParsedFrame> push(std::span<const std::uint8_t> bytes);
  const ParserStats& stats() const { return stats_; }

 private:
  std::optional<ParsedFrame> try_frame();  // from the front of buf_; pops what it consumed
  std::deque<std::uint8_t> buf_;
  ParserStats stats_;
};

// Sequence numbers per link: 0, 1, ..., 255, 0, ...
class SequenceCounter {
 public:
  std::uint8_t next() { return value_++; }

 private:
  std::uint8_t value_ = 0;
};

}  // namespace evtol::mavlink
