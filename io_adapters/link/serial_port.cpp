#include "io_adapters/link/serial_port.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>

#include "common/errno_text.h"

namespace evtol::io {
namespace {

speed_t speed_for(int baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 500000: return B500000;
    case 921600: return B921600;
    case 1000000: return B1000000;
    case 1500000: return B1500000;
    case 2000000: return B2000000;
    case 3000000: return B3000000;
    case 4000000: return B4000000;
    default: return 0;
  }
}

}  // namespace

bool SerialPort::supported_baud(int baud) { return speed_for(baud) != 0; }

SerialPort::SerialPort(const std::string& device, int baud) : device_(device), baud_(baud) {
  const speed_t speed = speed_for(baud);
  if (speed == 0) {
    throw SerialError(device + ": unsupported baud rate " + std::to_string(baud) +
                      " (9600, 19200, 38400, 57600, 115200, 230400, 460800, 500000, 921600, 1e6-4e6)");
  }
  fd_ = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw SerialError(device + ": cannot open: " + errno_text());
  termios t{};
  if (tcgetattr(fd_, &t) != 0) {
    const std::string e = errno_text();
    ::close(fd_);
    throw SerialError(device + ": not a serial port (tcgetattr: " + e + ")");
  }
  cfmakeraw(&t);                 // no echo, no canonical mode, no signals, 8 bits
  t.c_cflag &= ~static_cast<tcflag_t>(PARENB | CSTOPB | CSIZE | CRTSCTS);
  t.c_cflag |= CS8 | CLOCAL | CREAD;  // 8N1, ignore modem lines
  t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  if (cfsetispeed(&t, speed) != 0 || cfsetospeed(&t, speed) != 0 || tcsetattr(fd_, TCSANOW, &t) != 0) {
    const std::string e = errno_text();
    ::close(fd_);
    throw SerialError(device + ": cannot configure " + std::to_string(baud) + " 8N1 raw: " + e);
  }
  tcflush(fd_, TCIOFLUSH);
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

void SerialPort::write(std::span<const std::uint8_t> bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {  // output full: wait for room
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, 1000) <= 0) throw SerialError(device_ + ": write timed out");
      continue;
    }
    throw SerialError(device_ + ": write failed: " + errno_text());
  }
}

std::size_t SerialPort::read(std::span<std::uint8_t> out, int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, timeout_ms);
  if (r < 0) {
    if (errno == EINTR) return 0;
    throw SerialError(device_ + ": poll failed: " + errno_text());
  }
  if (r == 0) return 0;
  if ((p.revents & (POLLHUP | POLLERR)) && !(p.revents & POLLIN)) throw SerialError(device_ + ": hung up");
  const ssize_t n = ::read(fd_, out.data(), out.size());
  if (n < 0) {
    if (errno == EAGAIN || errno == EINTR) return 0;
    throw SerialError(device_ + ": read failed: " + errno_text());
  }
  return static_cast<std::size_t>(n);
}

}  // namespace evtol::io
