#include "io_adapters/link/tcp_link.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <thread>

#include "common/errno_text.h"
#include "io_adapters/link/ipv4.h"

namespace evtol::io {
namespace {

void no_delay(int fd) {
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
}

}  // namespace

std::unique_ptr<TcpLink> TcpLink::listen(const std::string& host, int port, int timeout_ms) {
  const std::string name = "tcp listen " + host + ":" + std::to_string(port);
  const sockaddr_in a = ipv4_address(host, port, name);
  const int s = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (s < 0) throw LinkError(name + ": socket: " + errno_text());
  const int one = 1;
  ::setsockopt(s, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(s, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0 || ::listen(s, 1) != 0) {
    const std::string e = errno_text();
    ::close(s);
    throw LinkError(name + ": " + e);
  }
  pollfd p{s, POLLIN, 0};
  const int r = ::poll(&p, 1, timeout_ms);
  if (r <= 0) {
    ::close(s);
    throw LinkError(name + ": no autopilot connected within " + std::to_string(timeout_ms) + " ms");
  }
  const int fd = ::accept4(s, nullptr, nullptr, SOCK_CLOEXEC);
  const std::string e = errno_text();
  ::close(s);  // one autopilot per link
  if (fd < 0) throw LinkError(name + ": accept: " + e);
  no_delay(fd);
  return std::unique_ptr<TcpLink>(new TcpLink(fd, name));
}

std::unique_ptr<TcpLink> TcpLink::connect(const std::string& host, int port, int timeout_ms) {
  const std::string name = "tcp " + host + ":" + std::to_string(port);
  const sockaddr_in a = ipv4_address(host, port, name);
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  std::string last = "timed out";
  do {
    const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) throw LinkError(name + ": socket: " + errno_text());
    if (::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0) {
      no_delay(fd);
      return std::unique_ptr<TcpLink>(new TcpLink(fd, name));
    }
    last = errno_text();
    ::close(fd);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the simulator side is not listening yet
  } while (std::chrono::steady_clock::now() < until);
  throw LinkError(name + ": cannot connect within " + std::to_string(timeout_ms) + " ms (" + last + ")");
}

TcpLink::~TcpLink() {
  if (fd_ >= 0) ::close(fd_);
}

void TcpLink::write(std::span<const std::uint8_t> bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::send(fd_, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    throw LinkError(name_ + ": send failed: " + errno_text());
  }
}

std::size_t TcpLink::read(std::span<std::uint8_t> out, int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, timeout_ms);
  if (r < 0) {
    if (errno == EINTR) return 0;
    throw LinkError(name_ + ": poll failed: " + errno_text());
  }
  if (r == 0) return 0;
  const ssize_t n = ::recv(fd_, out.data(), out.size(), 0);
  if (n == 0) throw LinkError(name_ + ": the peer closed the connection");
  if (n < 0) {
    if (errno == EAGAIN || errno == EINTR) return 0;
    throw LinkError(name_ + ": recv failed: " + errno_text());
  }
  return static_cast<std::size_t>(n);
}

}  // namespace evtol::io
