#pragma once
// CAN frames over SLCAN on a byte link (a USB-CAN dongle's serial port, or a
// pseudo-terminal), in either seat:
//   host: what a computer does with a dongle: at start "C", the bit rate ("S6" for
//     500 kbit/s) and "O"; replies (CR, z, BEL) are counted, not waited for;
//   device: what the dongle does: answers commands with CR (V, v, N with a version),
//     acknowledges each frame it is sent with z, so a host such as python-can's slcan
//     interface can sit on the other end of a pseudo-terminal.

#include <atomic>
#include <memory>
#include <mutex>
#include <vector>

#include "io_adapters/can/can_port.h"
#include "io_adapters/can/slcan.h"
#include "io_adapters/link/byte_link.h"

namespace evtol::can {

class SlcanPort : public CanPort {
 public:
  SlcanPort(std::unique_ptr<io::ByteLink> link, SlcanRole role, int bitrate);
  void send(const std::vector<CanFrame>& frames) override;  // throws io::LinkError
  // The frames that arrived within timeout_ms; throws io::LinkError when the link has gone.
  std::vector<CanFrame> receive(int timeout_ms) override;
  CanPortStats port_stats() const override {
    return {parser_.stats().frames, parser_.stats().bad_lines + parser_.stats().overlong_lines,
            parser_.stats().errors_received};
  }
  std::string describe() const override { return "SLCAN on " + link_->describe(); }
  const SlcanStats& stats() const { return parser_.stats(); }
  std::uint64_t bytes_sent() const { return bytes_sent_; }
  std::uint64_t bytes_received() const { return bytes_received_; }
  io::ByteLink& link() { return *link_; }

 private:
  std::unique_ptr<io::ByteLink> link_;
  SlcanRole role_;
  SlcanParser parser_;
  // send() and receive() (the device seat's replies) may run on two threads.
  std::mutex write_mutex_;
  std::atomic<std::uint64_t> bytes_sent_{0}, bytes_received_{0};
};

}  // namespace evtol::can
