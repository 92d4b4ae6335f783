#pragma once
// A CAN frame as the adapters carry it, classic or FD: 11- or 29-bit id, remote flag,
// up to 8 (classic) or 64 (FD) data bytes.

#include <array>
#include <cstdint>

namespace evtol::can {

struct CanFrame {
  std::uint32_t id = 0;  // without flags: 0..0x7FF standard, 0..0x1FFFFFFF extended
  bool extended = false, remote = false, fd = false, bitrate_switch = false;
  std::uint8_t len = 0;  // data bytes: 0..8 classic; FD: 0..8, 12, 16, 20, 24, 32, 48, 64
  std::array<std::uint8_t, 64> data{};
};

// The FD data lengths by DLC code 0..15 (ISO 11898-1).
inline constexpr std::array<std::uint8_t, 16> kFdLength{0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64};

// DLC code for a length, -1 if no code gives exactly that length.
inline int dlc_for_length(int len, bool fd) {
  if (len >= 0 && len <= 8) return len;
  if (!fd) return -1;
  for (int c = 9; c < 16; ++c) {
    if (kFdLength[static_cast<std::size_t>(c)] == len) return c;
  }
  return -1;
}

inline bool operator==(const CanFrame& a, const CanFrame& b) {
  if (a.id != b.id || a.extended != b.extended || a.remote != b.remote || a.fd != b.fd ||
      a.bitrate_switch != b.bitrate_switch || a.len != b.len) {
    return false;
  }
  for (int i = 0; i < a.len; ++i) {
    if (a.data[static_cast<std::size_t>(i)] != b.data[static_cast<std::size_t>(i)]) return false;
  }
  return true;
}

}  // namespace evtol::can
