#pragma once
// CRC-32 as MCAP uses it (the zlib / IEEE 802.3 CRC: reflected polynomial 0xEDB88320,
// initial value and final XOR 0xFFFFFFFF). Check value: crc32("123456789") = 0xCBF43926.

#include <array>
#include <cstddef>
#include <cstdint>

namespace evtol::recording {

namespace detail {
constexpr std::array<std::uint32_t, 256> crc32_table() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[i] = c;
  }
  return t;
}
inline constexpr std::array<std::uint32_t, 256> kCrc32Table = crc32_table();
}  // namespace detail

class Crc32 {
 public:
  void update(const std::uint8_t* data, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) state_ = detail::kCrc32Table[(state_ ^ data[i]) & 0xFFu] ^ (state_ >> 8);
  }
  std::uint32_t value() const { return state_ ^ 0xFFFFFFFFu; }

  static std::uint32_t of(const std::uint8_t* data, std::size_t n) {
    Crc32 c;
    c.update(data, n);
    return c.value();
  }

 private:
  std::uint32_t state_ = 0xFFFFFFFFu;
};

}  // namespace evtol::recording
