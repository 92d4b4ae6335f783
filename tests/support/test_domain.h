#pragma once
// A DDS domain (and a block of loopback ports) that no other test process running at the
// same time holds: ctest runs tests in parallel, and two processes on one domain would see
// each other's samples. Domains 100..199 are claimed with an exclusive lock on
// /tmp/evtol_test_domain_<d>.lock, held until the process exits; the ports of a test are
// test_port(k) = 40000 + 10 * domain + k (k < 10).

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <string>

namespace evtol::test {

inline int test_domain() {
  static const int domain = [] {
    for (int i = 0; i < 100; ++i) {
      const int d = 100 + static_cast<int>((getpid() + i) % 100);
      const std::string path = "/tmp/evtol_test_domain_" + std::to_string(d) + ".lock";
      const int fd = ::open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0666);
      if (fd < 0) continue;
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return d;  // the fd stays open: the lock lives with the process
      ::close(fd);
    }
    return 100 + static_cast<int>(getpid() % 100);  // every domain taken: fall back
  }();
  return domain;
}

inline int test_port(int k) { return 40000 + 10 * test_domain() + k; }

}  // namespace evtol::test
