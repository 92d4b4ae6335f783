// The raw serial port on a pseudo-terminal (the machine has no serial hardware; the
// adapters' tests use ptys the same way): MAVLink frames cross byte-exact at 921600
// baud, in both directions, and a silent wire times out instead of blocking.

#include "io_adapters/link/serial_port.h"

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <vector>

#include <gtest/gtest.h>

#include "io_adapters/mavlink/frame.h"

namespace evtol::io {
namespace {

struct Pty {
  int master = -1, slave = -1;
  std::string name;
  Pty() {
    char n[128];
    if (openpty(&master, &slave, n, nullptr, nullptr) != 0) throw std::runtime_error("openpty failed");
    name = n;
    termios t{};
    tcgetattr(master, &t);
    cfmakeraw(&t);
    tcsetattr(master, TCSANOW, &t);
  }
  ~Pty() {
    ::close(master);
    ::close(slave);
  }
};

std::vector<std::uint8_t> read_n(SerialPort& p, std::size_t n) {
  std::vector<std::uint8_t> got;
  std::uint8_t buf[256];
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (got.size() < n && std::chrono::steady_clock::now() < end) {
    const std::size_t k = p.read(buf, 50);
    got.insert(got.end(), buf, buf + k);
  }
  return got;
}

TEST(SerialPort, MavlinkFramesCrossAPtyByteExactInBothDirections) {
  Pty pty;
  SerialPort port(pty.name, 921600);
  mavlink::Message hb(mavlink::heartbeat());
  hb.set("type", 2);
  hb.set("mavlink_version", 3);
  const auto frame = mavlink::encode_v2(hb, 9, 1, 1);
  // Far side -> port: every byte value survives raw mode (no CR/LF or XON/XOFF handling).
  std::vector<std::uint8_t> all(256);
  for (int i = 0; i < 256; ++i) all[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(i);
  ASSERT_EQ(::write(pty.master, all.data(), all.size()), 256);
  EXPECT_EQ(read_n(port, 256), all);
  // Port -> far side: a MAVLink frame, parsed there.
  port.write(frame);
  std::vector<std::uint8_t> far(frame.size());
  std::size_t got = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (got < far.size() && std::chrono::steady_clock::now() < end) {
    const ssize_t n = ::read(pty.master, far.data() + got, far.size() - got);
    if (n > 0) got += static_cast<std::size_t>(n);
  }
  EXPECT_EQ(far, frame);
  mavlink::Parser parser;
  const auto frames = parser.push(far);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].header.sequence, 9);
}

TEST(SerialPort, ASilentWireTimesOut) {
  Pty pty;
  SerialPort port(pty.name, 115200);
  std::uint8_t buf[16];
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(port.read(buf, 100), 0u);
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GE(waited, 0.09);
  EXPECT_LT(waited, 1.0);
}

TEST(SerialPort, BadDeviceOrBaudIsNamed) {
  try {
    SerialPort p("/dev/no_such_tty", 115200);
    FAIL();
  } catch (const SerialError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/no_such_tty: cannot open"), std::string::npos);
  }
  Pty pty;
  try {
    SerialPort p(pty.name, 12345);
    FAIL();
  } catch (const SerialError& e) {
    EXPECT_NE(std::string(e.what()).find("unsupported baud rate 12345"), std::string::npos);
  }
  EXPECT_TRUE(SerialPort::supported_baud(921600));
  try {
    SerialPort p("/dev/null", 115200);  // not a tty
    FAIL();
  } catch (const SerialError& e) {
    EXPECT_NE(std::string(e.what()).find("not a serial port"), std::string::npos);
  }
}

}  // namespace
}  // namespace evtol::io
