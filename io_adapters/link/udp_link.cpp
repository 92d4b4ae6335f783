#include "io_adapters/link/udp_link.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "common/errno_text.h"
#include "io_adapters/link/ipv4.h"

namespace evtol::io {

std::unique_ptr<UdpLink> UdpLink::to(const std::string& host, int port) {
  const std::string name = "udp " + host + ":" + std::to_string(port);
  const sockaddr_in a = ipv4_address(host, port, name);
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw LinkError(name + ": socket: " + errno_text());
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const std::string e = errno_text();
    ::close(fd);
    throw LinkError(name + ": " + e);
  }
  return std::unique_ptr<UdpLink>(new UdpLink(fd, name, true));
}

std::unique_ptr<UdpLink> UdpLink::bind(const std::string& host, int port) {
  const std::string name = "udp bind " + host + ":" + std::to_string(port);
  const sockaddr_in a = ipv4_address(host, port, name);
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw LinkError(name + ": socket: " + errno_text());
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const std::string e = errno_text();
    ::close(fd);
    throw LinkError(name + ": " + e);
  }
  return std::unique_ptr<UdpLink>(new UdpLink(fd, name, false));
}

UdpLink::~UdpLink() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpLink::write(std::span<const std::uint8_t> bytes) {
  ssize_t n;
  if (connected_) {
    n = ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
  } else {
    if (!have_peer_) return;
    n = ::sendto(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL, reinterpret_cast<const sockaddr*>(peer_), peer_len_);
  }
  // ECONNREFUSED: nobody on the port yet (an earlier datagram bounced); UDP keeps no link.
  if (n < 0 && errno != ECONNREFUSED && errno != EINTR) throw LinkError(name_ + ": send failed: " + errno_text());
}

std::size_t UdpLink::read(std::span<std::uint8_t> out, int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, timeout_ms);
  if (r < 0) {
    if (errno == EINTR) return 0;
    throw LinkError(name_ + ": poll failed: " + errno_text());
  }
  if (r == 0) return 0;
  sockaddr_storage from{};
  socklen_t len = sizeof from;
  const ssize_t n = ::recvfrom(fd_, out.data(), out.size(), 0, reinterpret_cast<sockaddr*>(&from), &len);
  if (n < 0) {
    if (errno == EAGAIN || errno == EINTR || errno == ECONNREFUSED) return 0;
    throw LinkError(name_ + ": recv failed: " + errno_text());
  }
  if (!connected_ && len <= sizeof peer_) {
    std::memcpy(peer_, &from, len);
    peer_len_ = len;
    have_peer_ = true;
  }
  return static_cast<std::size_t>(n);
}

}  // namespace evtol::io
