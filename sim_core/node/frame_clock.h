#pragma once
// The node's clock: CLOCK_MONOTONIC in ns, and sleeping until an absolute deadline
// (clock_nanosleep TIMER_ABSTIME, so pacing errors never accumulate).

#include <cerrno>
#include <cstdint>
#include <ctime>

namespace evtol {

inline std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

// Returns early (false) only if interrupted by a signal.
inline bool sleep_until_ns(std::int64_t deadline_ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadline_ns / 1000000000LL);
  ts.tv_nsec = static_cast<long>(deadline_ns % 1000000000LL);
  for (;;) {
    const int rc = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
    if (rc == 0) return true;
    if (rc == EINTR) return false;
  }
}

}  // namespace evtol
