#include "io_adapters/mavlink/frame.h"

#include "io_adapters/mavlink/crc.h"

namespace evtol::mavlink {

std::vector<std::uint8_t> encode_v2(const Message& m, std::uint8_t seq, std::uint8_t sys, std::uint8_t comp) {
  std::span<const std::uint8_t> p = m.payload();
  std::size_t len = p.size();
  while (len > 1 && p[len - 1] == 0) --len;  // truncation keeps the first byte (v2 rule)
  const std::uint32_t id = m.def().id;
  std::vector<std::uint8_t> out(10 + len + 2, 0);
  out[0] = kStxV2;
  out[1] = static_cast<std::uint8_t>(len);
  out[4] = seq;
  out[5] = sys;
  out[6] = comp;
  out[7] = static_cast<std::uint8_t>(id & 0xFF);
  out[8] = static_cast<std::uint8_t>((id >> 8) & 0xFF);
  out[9] = static_cast<std::uint8_t>((id >> 16) & 0xFF);
  for (std::size_t i = 0; i < len; ++i) out[10 + i] = p[i];
  std::uint16_t crc = crc_x25(std::span<const std::uint8_t>(out.data() + 1, 9 + len));
  crc_accumulate(m.def().crc_extra, crc);
  out[10 + len] = static_cast<std::uint8_t>(crc & 0xFF);
  out[11 + len] = static_cast<std::uint8_t>(crc >> 8);
  return out;
}

std::vector<ParsedFrame> Parser::push(std::span<const std::uint8_t> bytes) {
  buf_.insert(buf_.end(), bytes.begin(), bytes.end());
  std::vector<ParsedFrame> out;
  for (;;) {
    // Drop bytes up to the next start marker.
    while (!buf_.empty() && buf_.front() != kStxV2 && buf_.front() != 0xFE) {
      buf_.pop_front();
      ++stats_.skipped_bytes;
    }
    if (buf_.empty()) break;
    const std::size_t before = buf_.size();
    std::optional<ParsedFrame> f = try_frame();
    if (f) out.push_back(std::move(*f));
    else if (buf_.size() == before) break;  // incomplete: wait for more bytes
  }
  return out;
}

std::optional<ParsedFrame> Parser::try_frame() {
  if (buf_.front() == 0xFE) {  // MAVLink v1: STX len seq sys comp msgid payload crc(2)
    if (buf_.size() < 2) return std::nullopt;
    const std::size_t total = 8u + buf_[1];
    if (buf_.size() < total) return std::nullopt;
    buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(total));
    ++stats_.v1_frames;
    return std::nullopt;
  }
  if (buf_.size() < 10) return std::nullopt;
  const std::uint8_t len = buf_[1], incompat = buf_[2];
  const std::size_t total = 10u + len + 2u + ((incompat & kIncompatSigned) ? 13u : 0u);
  if (buf_.size() < total) return std::nullopt;
  FrameHeader h;
  h.payload_length = len;
  h.incompat_flags = incompat;
  h.compat_flags = buf_[3];
  h.sequence = buf_[4];
  h.system_id = buf_[5];
  h.component_id = buf_[6];
  h.message_id = static_cast<std::uint32_t>(buf_[7]) | (static_cast<std::uint32_t>(buf_[8]) << 8) |
                 (static_cast<std::uint32_t>(buf_[9]) << 16);
  auto drop_marker = [&] {  // a bad frame: resynchronise from the byte after its marker
    buf_.pop_front();
    ++stats_.skipped_bytes;
  };
  const MessageDef* def = find_message(h.message_id);
  if (!def) {  // without its CRC_EXTRA it cannot be checked: it may be noise, so
    ++stats_.unknown_messages;  // resynchronise rather than trust its length
    drop_marker();
    return std::nullopt;
  }
  std::uint16_t crc = 0xFFFF;
  for (std::size_t i = 1; i < 10u + len; ++i) crc_accumulate(buf_[i], crc);
  crc_accumulate(def->crc_extra, crc);
  const std::uint16_t got = static_cast<std::uint16_t>(buf_[10u + len] | (buf_[11u + len] << 8));
  if (crc != got) {
    ++stats_.crc_errors;
    drop_marker();
    return std::nullopt;
  }
  if (len > def->payload_length) {
    ++stats_.oversize_payloads;
    drop_marker();
    return std::nullopt;
  }
  ParsedFrame f{h, Message(*def)};
  for (std::size_t i = 0; i < len; ++i) f.message.payload_bytes()[i] = buf_[10u + i];  // the rest stays zero
  buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(total));
  ++stats_.frames;
  return f;
}

}  // namespace evtol::mavlink
