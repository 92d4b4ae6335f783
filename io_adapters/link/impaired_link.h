#pragma once
// A byte link with a bad wire in between, for testing what a flight controller and the
// adapters do with it (docs/hardening.md, "Link impairments"). Each write (one batch of
// bytes: a sample's MAVLink messages, a frame's SLCAN lines) may be
//   dropped      with probability `drop`;
//   corrupted    each byte with probability `corrupt` has one bit flipped (the same on reads);
//   delayed      by latency_ms + a uniform +-jitter_ms, delivered in order (a wire keeps it:
//                a write is never delivered before an earlier one) by a sender thread.
// Seeded (`seed`): the same writes get the same impairments. Counters say what was done.
// A LinkError of the inner link on the sender thread comes back from the next write or read.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "io_adapters/link/byte_link.h"

namespace evtol::io {

struct LinkImpairment {
  double latency_ms = 0.0, jitter_ms = 0.0;
  double drop = 0.0;     // per write, 0..1
  double corrupt = 0.0;  // per byte, 0..1
  std::uint64_t seed = 1;
  bool any() const { return latency_ms > 0.0 || jitter_ms > 0.0 || drop > 0.0 || corrupt > 0.0; }
  std::string describe() const;
};

struct ImpairmentCounters {
  std::atomic<std::uint64_t> writes{0}, dropped{0}, delayed{0}, corrupted_out{0}, corrupted_in{0};
  std::string describe() const;
};

class ImpairedLink : public ByteLink {
 public:
  // Throws std::invalid_argument for a setting out of range (probabilities 0..1, times >= 0,
  // jitter <= latency).
  ImpairedLink(std::unique_ptr<ByteLink> inner, const LinkImpairment& impairment,
               std::shared_ptr<ImpairmentCounters> counters);
  ~ImpairedLink() override;
  ImpairedLink(const ImpairedLink&) = delete;
  ImpairedLink& operator=(const ImpairedLink&) = delete;

  void write(std::span<const std::uint8_t> bytes) override;
  std::size_t read(std::span<std::uint8_t> out, int timeout_ms) override;
  std::string describe() const override;

 private:
  using Clock = std::chrono::steady_clock;
  struct Pending {
    Clock::time_point due;
    std::vector<std::uint8_t> bytes;
  };
  double uniform();  // under rng_mutex_
  void corrupt(std::span<std::uint8_t> bytes, std::atomic<std::uint64_t>& count);
  void send_loop();
  void rethrow_sender_error();

  std::unique_ptr<ByteLink> inner_;
  LinkImpairment p_;
  std::shared_ptr<ImpairmentCounters> counters_;
  std::mutex rng_mutex_;
  std::uint64_t rng_state_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Pending> queue_;
  Clock::time_point last_due_{};
  bool stop_ = false;
  std::optional<std::string> sender_error_;
  std::thread sender_;
};

// Checks a setting as a program's command line reads it (invalid_argument naming the option).
void check_impairment(const LinkImpairment& p);

}  // namespace evtol::io
