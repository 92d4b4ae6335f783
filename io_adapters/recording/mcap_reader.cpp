#include "io_adapters/recording/mcap_reader.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include "io_adapters/recording/mcap_format.h"

namespace evtol::recording {
namespace {

// Reads fields of one record's content; a field past its end is a malformed record.
class Fields {
 public:
  Fields(const std::uint8_t* p, std::size_t n, std::uint64_t file_offset, const std::string& where)
      : p_(p), n_(n), base_(file_offset), where_(where) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(le(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }
  std::string str(const char* what) {
    const std::uint32_t len = u32();
    need(len, what);
    std::string s(reinterpret_cast<const char*>(p_ + i_), len);
    i_ += len;
    return s;
  }
  std::map<std::string, std::string> string_map(const char* what) {
    const std::uint32_t len = u32();
    need(len, what);
    const std::size_t end = i_ + len;
    std::map<std::string, std::string> m;
    while (i_ < end) {
      std::string k = str(what);
      m[k] = str(what);
    }
    if (i_ != end) fail(std::string(what) + ": map entries overrun its byte length");
    return m;
  }
  const std::uint8_t* here() const { return p_ + i_; }
  std::size_t left() const { return n_ - i_; }
  void skip(std::size_t k, const char* what) {
    need(k, what);
    i_ += k;
  }
  std::uint64_t offset() const { return base_ + i_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw McapError(where_ + ": byte " + std::to_string(base_ + i_) + ": " + what);
  }

 private:
  void need(std::uint64_t k, const char* what) {
    if (k > n_ - i_) fail(std::string(what) + ": " + std::to_string(k) + " bytes announced, " +
                          std::to_string(n_ - i_) + " left in the record");
  }
  std::uint64_t le(int k) {
    need(static_cast<std::uint64_t>(k), "field");
    std::uint64_t v = 0;
    for (int b = 0; b < k; ++b) v |= static_cast<std::uint64_t>(p_[i_ + b]) << (8 * b);
    i_ += k;
    return v;
  }
  const std::uint8_t* p_;
  std::size_t n_, i_ = 0;
  std::uint64_t base_;
  std::string where_;
};

class Parser {
 public:
  Parser(const std::vector<std::uint8_t>& b, const std::string& name) : b_(b), name_(name) {}

  McapContents run() {
    if (b_.size() < 8 || std::memcmp(b_.data(), kMcapMagic, 8) != 0) {
      throw McapError(name_ + ": byte 0: not an MCAP file (expected the magic 89 4D 43 41 50 30 0D 0A)");
    }
    std::size_t i = 8;
    bool first = true, data_end = false;
    std::uint32_t crc = mcap_crc32(0, b_.data(), 8);
    while (i < b_.size()) {
      if (b_.size() - i < 9) {  // a record header cut off: truncated
        c_.stopped = "byte " + std::to_string(i) + ": a record header (9 bytes) cut off, " +
                     std::to_string(b_.size() - i) + " left";
        break;
      }
      const std::uint8_t op = b_[i];
      std::uint64_t len = 0;
      for (int k = 0; k < 8; ++k) len |= static_cast<std::uint64_t>(b_[i + 1 + k]) << (8 * k);
      if (len > b_.size() - i - 9) {  // content cut off: truncated, or not a record at all
        c_.stopped = "byte " + std::to_string(i) + ": a record (opcode " + std::to_string(op) + ") of " +
                     std::to_string(len) + " bytes runs past the end of the file, " + std::to_string(b_.size() - i - 9) +
                     " left: truncated or corrupt";
        if (first && op != static_cast<std::uint8_t>(McapOp::kHeader)) {
          throw McapError(name_ + ": " + c_.stopped + "; the first record after the magic must be the header (opcode 0x01)");
        }
        break;
      }
      if (first && op != static_cast<std::uint8_t>(McapOp::kHeader)) {
        throw McapError(name_ + ": byte 8: expected the header record (opcode 0x01), found opcode " + std::to_string(op));
      }
      first = false;
      Fields f(b_.data() + i + 9, len, i + 9, name_);
      if (op == static_cast<std::uint8_t>(McapOp::kDataEnd)) {
        const std::uint32_t want = f.u32();
        if (want != 0 && want != crc) f.fail("data section CRC mismatch (file says " + std::to_string(want) +
                                              ", the bytes give " + std::to_string(crc) + ")");
        data_end = true;
        i += 9 + len;
        break;
      }
      crc = mcap_crc32(crc, b_.data() + i, 9 + len);
      record(op, f, /*in_chunk=*/false);
      i += 9 + len;
    }
    if (!data_end && c_.stopped.empty()) c_.stopped = "byte " + std::to_string(i) + ": the file ends without a DataEnd record";
    if (data_end) {
      // The summary and footer are not needed to read the data; a file is complete when
      // it ends in the magic.
      c_.complete = b_.size() >= i + 8 && std::memcmp(b_.data() + b_.size() - 8, kMcapMagic, 8) == 0;
    }
    return std::move(c_);
  }

 private:
  void record(std::uint8_t op, Fields& f, bool in_chunk) {
    switch (static_cast<McapOp>(op)) {
      case McapOp::kHeader:
        if (in_chunk) f.fail("a header record inside a chunk");
        c_.profile = f.str("header profile");
        c_.library = f.str("header library");
        break;
      case McapOp::kSchema: {
        McapSchema s;
        s.id = f.u16();
        s.name = f.str("schema name");
        s.encoding = f.str("schema encoding");
        s.data = f.str("schema data");
        if (s.id == 0) f.fail("schema id 0 (reserved)");
        c_.schemas[s.id] = std::move(s);
        break;
      }
      case McapOp::kChannel: {
        McapChannel ch;
        ch.id = f.u16();
        ch.schema_id = f.u16();
        ch.topic = f.str("channel topic");
        ch.message_encoding = f.str("channel message encoding");
        ch.metadata = f.string_map("channel metadata");
        if (ch.schema_id != 0 && !c_.schemas.count(ch.schema_id)) {
          f.fail("channel '" + ch.topic + "' names schema " + std::to_string(ch.schema_id) + ", not defined before it");
        }
        c_.channels[ch.id] = std::move(ch);
        break;
      }
      case McapOp::kMessage: {
        McapMessage m;
        m.channel_id = f.u16();
        m.sequence = f.u32();
        m.log_time_ns = f.u64();
        m.publish_time_ns = f.u64();
        if (!c_.channels.count(m.channel_id)) f.fail("message on channel " + std::to_string(m.channel_id) +
                                                    ", not defined before it");
        m.data.assign(f.here(), f.here() + f.left());
        c_.messages.push_back(std::move(m));
        break;
      }
      case McapOp::kChunk: {
        if (in_chunk) f.fail("a chunk inside a chunk");
        f.u64();  // message start time
        f.u64();  // message end time
        const std::uint64_t size = f.u64();
        const std::uint32_t want = f.u32();
        const std::string compression = f.str("chunk compression");
        const std::uint64_t n = f.u64();
        if (!compression.empty()) f.fail("chunk compressed with '" + compression + "' (this reader reads uncompressed chunks only)");
        if (n != size) f.fail("chunk records are " + std::to_string(n) + " bytes, its uncompressed size says " + std::to_string(size));
        if (n > f.left()) f.fail("chunk records overrun the chunk record");
        const std::uint64_t at = f.offset();
        const std::uint8_t* p = f.here();
        if (want != 0 && mcap_crc32(0, p, n) != want) f.fail("chunk CRC mismatch");
        std::size_t j = 0;
        while (j < n) {
          if (n - j < 9) throw McapError(name_ + ": byte " + std::to_string(at + j) + ": record header cut off inside a chunk");
          std::uint64_t len = 0;
          for (int k = 0; k < 8; ++k) len |= static_cast<std::uint64_t>(p[j + 1 + k]) << (8 * k);
          if (len > n - j - 9) throw McapError(name_ + ": byte " + std::to_string(at + j) + ": record overruns its chunk");
          Fields inner(p + j + 9, len, at + j + 9, name_);
          record(p[j], inner, true);
          j += 9 + len;
        }
        f.skip(n, "chunk records");
        break;
      }
      case McapOp::kFooter:
        f.fail("a footer record before the data end record");
      default:
        break;  // indexes, statistics, attachments, metadata: not needed to read messages
    }
  }

  const std::vector<std::uint8_t>& b_;
  std::string name_;
  McapContents c_;
};

}  // namespace

const McapChannel* McapContents::channel(const std::string& topic) const {
  for (const auto& [id, ch] : channels) {
    if (ch.topic == topic) return &ch;
  }
  return nullptr;
}

McapContents parse_mcap(const std::vector<std::uint8_t>& bytes, const std::string& name) {
  return Parser(bytes, name).run();
}

McapContents read_mcap(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw McapError(path + ": cannot open: " + std::strerror(errno));
  const std::streamoff size = in.tellg();
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(std::max<std::streamoff>(size, 0)));
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()))) {
    throw McapError(path + ": read failed");
  }
  return parse_mcap(bytes, path);
}

}  // namespace evtol::recording
