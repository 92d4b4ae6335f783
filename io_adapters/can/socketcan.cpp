#include "io_adapters/can/socketcan.h"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "common/errno_text.h"
#include "io_adapters/link/byte_link.h"

namespace evtol::can {

std::vector<std::uint8_t> to_socketcan(const CanFrame& f) {
  if (f.id > (f.extended ? CAN_EFF_MASK : CAN_SFF_MASK)) throw std::invalid_argument("CAN id out of range");
  if (dlc_for_length(f.len, f.fd) < 0) throw std::invalid_argument("no CAN DLC for " + std::to_string(f.len) + " bytes");
  if (f.fd && f.remote) throw std::invalid_argument("CAN FD has no remote frames");
  canid_t id = f.id;
  if (f.extended) id |= CAN_EFF_FLAG;
  if (f.remote) id |= CAN_RTR_FLAG;
  if (f.fd) {
    canfd_frame k{};
    k.can_id = id;
    k.len = f.len;
    k.flags = f.bitrate_switch ? CANFD_BRS : 0;
    std::memcpy(k.data, f.data.data(), f.len);
    std::vector<std::uint8_t> out(CANFD_MTU);
    std::memcpy(out.data(), &k, CANFD_MTU);
    return out;
  }
  can_frame k{};
  k.can_id = id;
  k.len = f.len;
  std::memcpy(k.data, f.data.data(), f.len);
  std::vector<std::uint8_t> out(CAN_MTU);
  std::memcpy(out.data(), &k, CAN_MTU);
  return out;
}

bool from_socketcan(std::span<const std::uint8_t> b, CanFrame& f) {
  f = CanFrame{};
  if (b.size() == CANFD_MTU) {
    canfd_frame k;
    std::memcpy(&k, b.data(), CANFD_MTU);
    if (k.can_id & CAN_ERR_FLAG || dlc_for_length(k.len, true) < 0) return false;
    f.fd = true;
    f.bitrate_switch = (k.flags & CANFD_BRS) != 0;
    f.extended = (k.can_id & CAN_EFF_FLAG) != 0;
    f.id = k.can_id & (f.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
    f.len = k.len;
    std::memcpy(f.data.data(), k.data, k.len);
    return true;
  }
  if (b.size() == CAN_MTU) {
    can_frame k;
    std::memcpy(&k, b.data(), CAN_MTU);
    if (k.can_id & CAN_ERR_FLAG || k.len > 8) return false;
    f.extended = (k.can_id & CAN_EFF_FLAG) != 0;
    f.remote = (k.can_id & CAN_RTR_FLAG) != 0;
    f.id = k.can_id & (f.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
    f.len = k.len;
    std::memcpy(f.data.data(), k.data, k.len);
    return true;
  }
  return false;
}

SocketCanPort::SocketCanPort(const std::string& interface) : interface_(interface) {
  if (interface.empty() || interface.size() >= IFNAMSIZ) {
    throw io::LinkError("SocketCAN: interface name '" + interface + "' must be 1.." + std::to_string(IFNAMSIZ - 1) +
                        " characters");
  }
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) throw io::LinkError("SocketCAN " + interface + ": cannot open a CAN socket: " + errno_text());
  const unsigned index = ::if_nametoindex(interface.c_str());
  if (index == 0) {
    const std::string e = errno_text();
    ::close(fd_);
    throw io::LinkError("SocketCAN: no interface '" + interface + "': " + e);
  }
  const int on = 1;
  ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on);  // FD where the interface has it
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(index);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    const std::string e = errno_text();
    ::close(fd_);
    throw io::LinkError("SocketCAN " + interface + ": bind: " + e);
  }
}

SocketCanPort::~SocketCanPort() {
  if (fd_ >= 0) ::close(fd_);
}

void SocketCanPort::send(const std::vector<CanFrame>& frames) {
  for (const CanFrame& f : frames) {
    const std::vector<std::uint8_t> k = to_socketcan(f);
    for (;;) {
      const ssize_t n = ::write(fd_, k.data(), k.size());
      if (n == static_cast<ssize_t>(k.size())) break;
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && (errno == ENOBUFS || errno == EAGAIN)) {  // the queue is full: wait for room
        pollfd p{fd_, POLLOUT, 0};
        if (::poll(&p, 1, 100) > 0) continue;
      }
      throw io::LinkError(describe() + ": write failed: " + errno_text());
    }
  }
}

std::vector<CanFrame> SocketCanPort::receive(int timeout_ms) {
  std::vector<CanFrame> out;
  pollfd p{fd_, POLLIN, 0};
  int r = ::poll(&p, 1, timeout_ms);
  while (r > 0) {
    if (p.revents & (POLLERR | POLLHUP | POLLNVAL)) throw io::LinkError(describe() + ": the interface went away");
    std::uint8_t buf[CANFD_MTU];
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) break;
      throw io::LinkError(describe() + ": read failed: " + errno_text());
    }
    CanFrame f;
    if (from_socketcan({buf, static_cast<std::size_t>(n)}, f)) {
      ++stats_.frames_received;
      out.push_back(f);
    } else {
      ++stats_.bad_input;
    }
    r = ::poll(&p, 1, 0);
  }
  if (r < 0 && errno != EINTR) throw io::LinkError(describe() + ": poll failed: " + errno_text());
  return out;
}

}  // namespace evtol::can
