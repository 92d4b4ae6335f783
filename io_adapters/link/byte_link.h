#pragma once
// A byte stream to a flight controller: a serial port, a pseudo-terminal, or TCP (PX4's
// simulator convention: the simulator side listens on 4560, the autopilot connects).
// Writes send everything or throw; reads wait at most a timeout and return what came
// (0 on timeout). LinkError means the link has gone (hang-up, peer closed): the owner
// closes it and opens a new one (io_adapters/link/open_link.h) when it wants to reconnect.

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

namespace evtol::io {

class LinkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ByteLink {
 public:
  virtual ~ByteLink() = default;
  virtual void write(std::span<const std::uint8_t> bytes) = 0;
  virtual std::size_t read(std::span<std::uint8_t> out, int timeout_ms) = 0;
  virtual std::string describe() const = 0;
};

}  // namespace evtol::io
