#include "idl/sample_guard.h"

#include <spdlog/spdlog.h>

namespace evtol::dds {

void RejectedSamples::reject(const std::string& why, const eprosima::fastrtps::rtps::SerializedPayload_t& payload) {
  std::uint64_t hash = 1469598103934665603ull;  // FNV-1a, 64 bit
  for (std::uint32_t i = 0; i < payload.length; ++i) hash = (hash ^ payload.data[i]) * 1099511628211ull;
  std::lock_guard<std::mutex> lock(mutex_);
  for (Seen& s : seen_) {
    if (s.data == payload.data && s.length == payload.length && s.hash == hash && s.data != nullptr) {
      s = Seen{};  // its second reading: counted already
      return;
    }
  }
  seen_[next_seen_] = Seen{payload.data, payload.length, hash};
  next_seen_ = (next_seen_ + 1) % seen_.size();
  const std::uint64_t n = ++count_;
  last_ = why;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_log_ >= std::chrono::seconds(1)) {
    spdlog::error("{}: sample refused: {} ({} refused on this topic, {} since the last report)", topic_, why, n,
                  n - logged_count_);
    last_log_ = now;
    logged_count_ = n;
  }
}

std::string RejectedSamples::last_reason() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_;
}

}  // namespace evtol::dds
