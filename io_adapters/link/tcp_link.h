#pragma once
// MAVLink over TCP, PX4's simulator convention (../shared/specs/px4_user_guide_simulation_excerpt.md):
// the simulator side listens (port 4560 by default) and the autopilot connects, with
// TCP_NODELAY on both ends so a 100-byte HIL frame is not held back by Nagle.
//   TcpLink::listen(host, port, timeout): waits for one autopilot to connect;
//   TcpLink::connect(host, port, timeout): the autopilot side, retrying until the
//     simulator side listens.
// Hosts are IPv4 literals; our configs and tests use 127.0.0.1 only.

#include <memory>
#include <string>

#include "io_adapters/link/byte_link.h"

namespace evtol::io {

class TcpLink : public ByteLink {
 public:
  // Both throw LinkError on timeout or failure, naming the address.
  static std::unique_ptr<TcpLink> listen(const std::string& host, int port, int timeout_ms);
  static std::unique_ptr<TcpLink> connect(const std::string& host, int port, int timeout_ms);
  ~TcpLink() override;
  TcpLink(const TcpLink&) = delete;
  TcpLink& operator=(const TcpLink&) = delete;

  void write(std::span<const std::uint8_t> bytes) override;
  std::size_t read(std::span<std::uint8_t> out, int timeout_ms) override;
  std::string describe() const override { return name_; }

 private:
  TcpLink(int fd, std::string name) : fd_(fd), name_(std::move(name)) {}
  int fd_ = -1;
  std::string name_;
};

}  // namespace evtol::io
