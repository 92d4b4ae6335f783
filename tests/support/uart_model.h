#pragma once
// What a UART receiving at rx_baud makes of bytes sent at tx_baud (8N1, back to back,
// idle high): it waits for a falling edge (start bit), samples the 8 data bits at the
// middles of its own bit times, LSB first, and checks the stop bit; a framing error
// delivers a 0 byte (Linux's raw mode without IGNPAR/PARMRK). At equal rates it is the
// identity; at a mismatch it is the garbage a wrong baud setting produces, which the
// tests feed to the adapters.

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace evtol::test {

inline std::vector<std::uint8_t> uart_as_received(std::span<const std::uint8_t> sent, double tx_baud, double rx_baud) {
  const double tt = 1.0 / tx_baud, tr = 1.0 / rx_baud;
  const double end = static_cast<double>(sent.size()) * 10.0 * tt;
  auto level = [&](double t) {
    if (t < 0.0) return 1;
    const auto idx = static_cast<std::size_t>(std::floor(t / tt));
    const std::size_t frame = idx / 10, bit = idx % 10;
    if (frame >= sent.size()) return 1;
    if (bit == 0) return 0;  // start
    if (bit == 9) return 1;  // stop
    return (sent[frame] >> (bit - 1)) & 1;
  };
  std::vector<std::uint8_t> out;
  double t = 0.0;
  const double step = tr / 16.0;  // 16x oversampling to find edges
  while (t < end) {
    if (level(t) != 0) {
      t += step;
      continue;
    }
    std::uint8_t b = 0;
    for (int i = 0; i < 8; ++i) b = static_cast<std::uint8_t>(b | level(t + (1.5 + i) * tr) << i);
    const bool framing_error = level(t + 9.5 * tr) == 0;
    out.push_back(framing_error ? 0 : b);
    t += 9.5 * tr;
    while (t < end && level(t) == 0) t += step;  // back to idle before the next start
  }
  return out;
}

}  // namespace evtol::test
