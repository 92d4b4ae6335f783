#include "io_adapters/can/slcan.h"

#include <cstdio>
#include <stdexcept>

namespace evtol::can {
namespace {

constexpr std::size_t kMaxLine = 1 + 8 + 1 + 128 + 4;  // 'D', 8 id digits, DLC, 64 bytes, timestamp

int hex(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

const char* kHex = "0123456789ABCDEF";

// A frame line (without CR); false if malformed.
bool parse_frame(const std::string& l, CanFrame& f) {
  const char k = l[0];
  f = CanFrame{};
  f.extended = k == 'T' || k == 'R' || k == 'D' || k == 'B';
  f.remote = k == 'r' || k == 'R';
  f.fd = k == 'd' || k == 'D' || k == 'b' || k == 'B';
  f.bitrate_switch = k == 'b' || k == 'B';
  const std::size_t id_digits = f.extended ? 8 : 3;
  if (l.size() < 1 + id_digits + 1) return false;
  std::uint32_t id = 0;
  for (std::size_t i = 1; i <= id_digits; ++i) {
    const int h = hex(l[i]);
    if (h < 0) return false;
    id = id << 4 | static_cast<std::uint32_t>(h);
  }
  if (id > (f.extended ? 0x1FFFFFFFu : 0x7FFu)) return false;
  f.id = id;
  const int dlc = hex(l[1 + id_digits]);
  if (dlc < 0 || (!f.fd && dlc > 8)) return false;
  f.len = f.fd ? kFdLength[static_cast<std::size_t>(dlc)] : static_cast<std::uint8_t>(dlc);
  const std::size_t data_at = 2 + id_digits;
  const std::size_t data_digits = f.remote ? 0 : 2u * f.len;
  const std::size_t rest = l.size() - data_at;
  if (rest != data_digits && rest != data_digits + 4) return false;  // data, then maybe a timestamp
  for (std::size_t i = 0; i < data_digits / 2; ++i) {
    const int a = hex(l[data_at + 2 * i]), b = hex(l[data_at + 2 * i + 1]);
    if (a < 0 || b < 0) return false;
    f.data[i] = static_cast<std::uint8_t>(a << 4 | b);
  }
  for (std::size_t i = data_at + data_digits; i < l.size(); ++i) {
    if (hex(l[i]) < 0) return false;
  }
  return true;
}

}  // namespace

std::string slcan_encode(const CanFrame& f) {
  if (f.id > (f.extended ? 0x1FFFFFFFu : 0x7FFu)) {
    throw std::invalid_argument("SLCAN: id " + std::to_string(f.id) + " out of range for a " +
                                (f.extended ? "29" : "11") + "-bit id");
  }
  if (f.fd && f.remote) throw std::invalid_argument("SLCAN: CAN FD has no remote frames");
  const int dlc = dlc_for_length(f.len, f.fd);
  if (dlc < 0) throw std::invalid_argument("SLCAN: no DLC code for " + std::to_string(f.len) + " data bytes");
  char k;
  if (f.fd) k = f.bitrate_switch ? 'b' : 'd';
  else k = f.remote ? 'r' : 't';
  if (f.extended) k = static_cast<char>(k - 'a' + 'A');
  std::string s(1, k);
  const int digits = f.extended ? 8 : 3;
  for (int i = digits - 1; i >= 0; --i) s += kHex[(f.id >> (4 * i)) & 0xF];
  s += kHex[dlc];
  if (!f.remote) {
    for (int i = 0; i < f.len; ++i) {
      s += kHex[f.data[static_cast<std::size_t>(i)] >> 4];
      s += kHex[f.data[static_cast<std::size_t>(i)] & 0xF];
    }
  }
  s += '\r';
  return s;
}

std::string slcan_bitrate_command(int bitrate) {
  const int rates[] = {10000, 20000, 50000, 100000, 125000, 250000, 500000, 800000, 1000000};
  for (int i = 0; i < 9; ++i) {
    // 'S' and one digit (SLCAN's S0..S8), built directly: GCC 12 at -O3 reports a
    // false -Wrestrict on "S" + std::to_string(i) (GCC bug 105329).
    if (rates[i] == bitrate) return std::string{'S', static_cast<char>('0' + i)};
  }
  throw std::invalid_argument("SLCAN: no bit-rate code for " + std::to_string(bitrate) +
                              " bit/s (10k, 20k, 50k, 100k, 125k, 250k, 500k, 800k, 1M)");
}

void SlcanParser::line_done(std::vector<SlcanItem>& out) {
  if (overlong_) {
    ++stats_.overlong_lines;
  } else if (line_.empty()) {
    ++stats_.replies;
    out.emplace_back(SlcanReply{SlcanReply::kOk});
  } else if (line_ == "z" || line_ == "Z") {
    ++stats_.replies;
    out.emplace_back(SlcanReply{SlcanReply::kTransmitted});
  } else {
    const char k = line_[0];
    if (k == 't' || k == 'T' || k == 'r' || k == 'R' || k == 'd' || k == 'D' || k == 'b' || k == 'B') {
      CanFrame f;
      if (parse_frame(line_, f)) {
        ++stats_.frames;
        out.emplace_back(f);
      } else {
        ++stats_.bad_lines;
      }
    } else if (std::string("SOLCVvNFZMms").find(k) != std::string::npos) {
      ++stats_.commands;
      out.emplace_back(SlcanCommand{line_});
    } else {
      ++stats_.bad_lines;
    }
  }
  line_.clear();
  overlong_ = false;
}

std::vector<SlcanItem> SlcanParser::push(std::span<const std::uint8_t> bytes) {
  std::vector<SlcanItem> out;
  for (const std::uint8_t b : bytes) {
    if (b == '\r' || b == '\n') {
      if (b == '\n' && line_.empty() && !overlong_) continue;  // CR LF from some dongles
      line_done(out);
    } else if (b == 0x07) {
      if (!line_.empty() || overlong_) line_done(out);  // a BEL ends what came before it
      ++stats_.errors_received;
      out.emplace_back(SlcanReply{SlcanReply::kError});
    } else if (line_.size() >= kMaxLine) {
      overlong_ = true;
    } else {
      line_ += static_cast<char>(b);
    }
  }
  return out;
}

}  // namespace evtol::can
