#pragma once
// MAVLink over UDP, PX4's other simulator transport (simulator_mavlink -u PORT): the
// autopilot binds a port and waits for the first datagram from the simulator; the
// simulator sends to that port and takes the replies on its own socket.
//   UdpLink::to(host, port): the simulator side, a connected socket to the autopilot;
//   UdpLink::bind(host, port): the autopilot side; it answers whoever sent last.
// One write is one datagram (a few MAVLink frames, well under any MTU on loopback).

#include <memory>
#include <string>

#include "io_adapters/link/byte_link.h"

namespace evtol::io {

class UdpLink : public ByteLink {
 public:
  static std::unique_ptr<UdpLink> to(const std::string& host, int port);    // throws LinkError
  static std::unique_ptr<UdpLink> bind(const std::string& host, int port);  // throws LinkError
  ~UdpLink() override;
  UdpLink(const UdpLink&) = delete;
  UdpLink& operator=(const UdpLink&) = delete;

  // Before the first datagram arrives the bound side has no peer: its writes are dropped.
  void write(std::span<const std::uint8_t> bytes) override;
  std::size_t read(std::span<std::uint8_t> out, int timeout_ms) override;
  std::string describe() const override { return name_; }

 private:
  UdpLink(int fd, std::string name, bool connected) : fd_(fd), name_(std::move(name)), connected_(connected) {}
  int fd_ = -1;
  std::string name_;
  bool connected_ = false, have_peer_ = false;
  unsigned char peer_[128] = {};  // sockaddr_storage of the last sender
  unsigned peer_len_ = 0;
};

}  // namespace evtol::io
