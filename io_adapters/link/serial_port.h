#pragma once
// A serial port in raw mode for the MAVLink and SLCAN adapters (termios): 8 data bits,
// no parity, 1 stop bit, no flow control, no echo or line processing, baud rates up to
// 921600 (and above where the platform defines them). Reads wait with poll() for at most
// a timeout, so an adapter never blocks forever on a silent wire. Tested on a
// pseudo-terminal (tests/unit/serial_port_test.cpp).

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

#include "io_adapters/link/byte_link.h"

namespace evtol::io {

class SerialError : public LinkError {
 public:
  using LinkError::LinkError;
};

class SerialPort : public ByteLink {
 public:
  // Opens `device` (e.g. /dev/ttyUSB0, or a pty) at `baud`; throws SerialError naming
  // the device and the reason (no such device, unsupported baud, termios failure).
  SerialPort(const std::string& device, int baud);
  ~SerialPort() override;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // Writes all bytes (retrying short writes); throws SerialError on failure.
  void write(std::span<const std::uint8_t> bytes) override;
  // Reads what is available within timeout_ms (0: do not wait) into `out`; returns the
  // count (0 on timeout). Throws SerialError if the port has gone (hang-up).
  std::size_t read(std::span<std::uint8_t> out, int timeout_ms) override;
  std::string describe() const override { return "serial " + device_ + " " + std::to_string(baud_) + " 8N1"; }

  const std::string& device() const { return device_; }
  int baud() const { return baud_; }

  // True for the rates the port accepts (standard termios rates up to 4 Mbit/s).
  static bool supported_baud(int baud);

 private:
  std::string device_;
  int baud_ = 0;
  int fd_ = -1;
};

}  // namespace evtol::io
