#pragma once
// CRC-16/MCRF4XX (MAVLink's "X.25" checksum): polynomial 0x1021 reflected, initial
// 0xFFFF, no final XOR; the accumulate step of the MAVLink reference (checksum.h).

#include <cstdint>
#include <span>
#include <string_view>

namespace evtol::mavlink {

inline void crc_accumulate(std::uint8_t data, std::uint16_t& crc) {
  std::uint8_t tmp = static_cast<std::uint8_t>(data ^ static_cast<std::uint8_t>(crc & 0xFF));
  tmp = static_cast<std::uint8_t>(tmp ^ static_cast<std::uint8_t>(tmp << 4));
  crc = static_cast<std::uint16_t>((crc >> 8) ^ (static_cast<std::uint16_t>(tmp) << 8) ^
                                   (static_cast<std::uint16_t>(tmp) << 3) ^ (tmp >> 4));
}

inline std::uint16_t crc_x25(std::span<const std::uint8_t> bytes, std::uint16_t crc = 0xFFFF) {
  for (std::uint8_t b : bytes) crc_accumulate(b, crc);
  return crc;
}

inline void crc_accumulate(std::string_view s, std::uint16_t& crc) {
  for (char c : s) crc_accumulate(static_cast<std::uint8_t>(c), crc);
}

}  // namespace evtol::mavlink
