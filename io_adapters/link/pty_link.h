#pragma once
// The board end of a pseudo-terminal pair, for a controller that plays the flight
// controller on a serial wire (the stub as FC): it opens the master side, puts the
// terminal in raw 8N1 mode and makes `link_path` a symbolic link to the slave device,
// which the adapter opens as its serial port (io_adapters/link/serial_port.h). While no
// adapter has the slave open, reads time out and writes are dropped (a board talking to
// an unplugged cable); an adapter that closes and reopens the device reconnects.
// Removes the symbolic link when destroyed.

#include <string>

#include "io_adapters/link/byte_link.h"

namespace evtol::io {

class PtyLink : public ByteLink {
 public:
  explicit PtyLink(std::string link_path);  // throws LinkError naming the path and the reason
  ~PtyLink() override;
  PtyLink(const PtyLink&) = delete;
  PtyLink& operator=(const PtyLink&) = delete;

  void write(std::span<const std::uint8_t> bytes) override;
  std::size_t read(std::span<std::uint8_t> out, int timeout_ms) override;
  std::string describe() const override { return "pty " + link_path_ + " -> " + slave_; }
  const std::string& slave_path() const { return slave_; }
  std::uint64_t dropped_bytes() const { return dropped_; }

 private:
  std::string link_path_, slave_;
  int master_ = -1;
  std::uint64_t dropped_ = 0;
};

}  // namespace evtol::io
