#include "io_adapters/link/pty_link.h"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <thread>

#include "common/errno_text.h"

namespace evtol::io {

PtyLink::PtyLink(std::string link_path) : link_path_(std::move(link_path)) {
  master_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (master_ < 0) throw LinkError("pty " + link_path_ + ": posix_openpt: " + errno_text());
  char name[128];
  if (::grantpt(master_) != 0 || ::unlockpt(master_) != 0 || ::ptsname_r(master_, name, sizeof name) != 0) {
    const std::string e = errno_text();
    ::close(master_);
    throw LinkError("pty " + link_path_ + ": cannot set up the slave: " + e);
  }
  slave_ = name;
  termios t{};
  if (::tcgetattr(master_, &t) == 0) {
    ::cfmakeraw(&t);
    t.c_cflag |= CLOCAL | CREAD;
    ::tcsetattr(master_, TCSANOW, &t);
  }
  ::unlink(link_path_.c_str());  // a stale link from an earlier run
  if (::symlink(slave_.c_str(), link_path_.c_str()) != 0) {
    const std::string e = errno_text();
    ::close(master_);
    throw LinkError("pty " + link_path_ + ": cannot create the link to " + slave_ + ": " + e);
  }
}

PtyLink::~PtyLink() {
  ::unlink(link_path_.c_str());
  if (master_ >= 0) ::close(master_);
}

void PtyLink::write(std::span<const std::uint8_t> bytes) {
  std::size_t done = 0;
  int waits = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(master_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK) && ++waits < 100) {  // the reader is behind
      pollfd p{master_, POLLOUT, 0};
      ::poll(&p, 1, 10);
      continue;
    }
    dropped_ += bytes.size() - done;  // nobody on the other end (EIO), or stuck: the bytes are lost
    return;
  }
}

std::size_t PtyLink::read(std::span<std::uint8_t> out, int timeout_ms) {
  pollfd p{master_, POLLIN, 0};
  const int r = ::poll(&p, 1, timeout_ms);
  if (r < 0) {
    if (errno == EINTR) return 0;
    throw LinkError(describe() + ": poll failed: " + errno_text());
  }
  if (r == 0) return 0;
  const ssize_t n = ::read(master_, out.data(), out.size());
  if (n > 0) return static_cast<std::size_t>(n);
  if (n < 0 && (errno == EAGAIN || errno == EINTR)) return 0;
  // EIO: no process has the slave open (yet, or any more). poll() reports POLLHUP at
  // once in that state, so wait out the timeout here rather than spin.
  std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms > 0 ? std::min(timeout_ms, 50) : 0));
  return 0;
}

}  // namespace evtol::io
