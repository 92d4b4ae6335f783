#pragma once
// SocketCAN (Linux <linux/can.h>, <linux/can/raw.h>; ../shared/specs/socketcan_notes.md):
// a raw CAN socket bound to one interface, CAN FD frames enabled, so classic and FD
// frames both pass. The frame conversions are pure functions, tested without a socket
// (this machine has no CAN interface and no vcan module).

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "io_adapters/can/can_port.h"

namespace evtol::can {

// Our frame -> the kernel's struct can_frame (16 bytes, CAN_MTU) or struct canfd_frame
// (72 bytes, CANFD_MTU) as written to the socket. Throws std::invalid_argument for a
// frame CAN cannot carry.
std::vector<std::uint8_t> to_socketcan(const CanFrame& f);
// What read() returned (CAN_MTU or CANFD_MTU bytes) -> our frame; false for a size that is
// neither, or an error frame (CAN_ERR_FLAG).
bool from_socketcan(std::span<const std::uint8_t> bytes, CanFrame& out);

class SocketCanPort : public CanPort {
 public:
  explicit SocketCanPort(const std::string& interface);  // throws io::LinkError naming it and why
  ~SocketCanPort() override;
  SocketCanPort(const SocketCanPort&) = delete;
  SocketCanPort& operator=(const SocketCanPort&) = delete;
  void send(const std::vector<CanFrame>& frames) override;
  std::vector<CanFrame> receive(int timeout_ms) override;
  CanPortStats port_stats() const override { return stats_; }
  std::string describe() const override { return "SocketCAN " + interface_; }

 private:
  std::string interface_;
  int fd_ = -1;
  CanPortStats stats_;
};

}  // namespace evtol::can
