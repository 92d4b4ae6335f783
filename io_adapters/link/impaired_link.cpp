#include "io_adapters/link/impaired_link.h"

#include <cstdio>
#include <stdexcept>

#include "common/number_text.h"

namespace evtol::io {

std::string LinkImpairment::describe() const {
  return "latency " + number_text(latency_ms) + " +- " + number_text(jitter_ms) + " ms, drop " + number_text(drop) +
         " per write, corrupt " + number_text(corrupt) + " per byte, seed " + std::to_string(seed);
}

std::string ImpairmentCounters::describe() const {
  return "impaired link: " + std::to_string(writes.load()) + " writes, " + std::to_string(dropped.load()) + " dropped, " +
         std::to_string(delayed.load()) + " delayed, " + std::to_string(corrupted_out.load()) + " bytes corrupted out, " +
         std::to_string(corrupted_in.load()) + " in";
}

void check_impairment(const LinkImpairment& p) {
  if (!(p.drop >= 0.0 && p.drop <= 1.0)) throw std::invalid_argument("--impair-drop: expected 0..1, got " + number_text(p.drop));
  if (!(p.corrupt >= 0.0 && p.corrupt <= 1.0)) {
    throw std::invalid_argument("--impair-corrupt: expected 0..1, got " + number_text(p.corrupt));
  }
  if (!(p.latency_ms >= 0.0 && p.latency_ms <= 60000.0)) {
    throw std::invalid_argument("--impair-latency-ms: expected 0..60000, got " + number_text(p.latency_ms));
  }
  if (!(p.jitter_ms >= 0.0 && p.jitter_ms <= p.latency_ms)) {
    throw std::invalid_argument("--impair-jitter-ms: expected 0..the latency (" + number_text(p.latency_ms) + "), got " +
                                number_text(p.jitter_ms));
  }
}

ImpairedLink::ImpairedLink(std::unique_ptr<ByteLink> inner, const LinkImpairment& impairment,
                           std::shared_ptr<ImpairmentCounters> counters)
    : inner_(std::move(inner)), p_(impairment), counters_(std::move(counters)), rng_state_(impairment.seed) {
  check_impairment(p_);
  if (p_.latency_ms > 0.0) sender_ = std::thread([this] { send_loop(); });
}

ImpairedLink::~ImpairedLink() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  if (sender_.joinable()) sender_.join();
}

double ImpairedLink::uniform() {
  // SplitMix64 (Steele, Lea & Flood 2014): seeded, the same on every platform.
  std::uint64_t z = (rng_state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
}

void ImpairedLink::corrupt(std::span<std::uint8_t> bytes, std::atomic<std::uint64_t>& count) {
  if (p_.corrupt <= 0.0) return;
  std::lock_guard<std::mutex> lock(rng_mutex_);
  for (std::uint8_t& b : bytes) {
    if (uniform() < p_.corrupt) {
      b ^= static_cast<std::uint8_t>(1u << static_cast<unsigned>(uniform() * 8.0));
      ++count;
    }
  }
}

void ImpairedLink::rethrow_sender_error() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (sender_error_) throw LinkError(*sender_error_);
}

void ImpairedLink::write(std::span<const std::uint8_t> bytes) {
  rethrow_sender_error();
  ++counters_->writes;
  double u_drop = 1.0, u_jitter = 0.5;
  {
    std::lock_guard<std::mutex> lock(rng_mutex_);
    if (p_.drop > 0.0) u_drop = uniform();
    if (p_.jitter_ms > 0.0) u_jitter = uniform();
  }
  if (u_drop < p_.drop) {
    ++counters_->dropped;
    return;
  }
  std::vector<std::uint8_t> copy(bytes.begin(), bytes.end());
  corrupt(copy, counters_->corrupted_out);
  if (p_.latency_ms <= 0.0) {
    inner_->write(copy);
    return;
  }
  const double delay_ms = p_.latency_ms + (2.0 * u_jitter - 1.0) * p_.jitter_ms;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Clock::time_point due = Clock::now() + std::chrono::microseconds(static_cast<std::int64_t>(delay_ms * 1000.0));
    if (due < last_due_) due = last_due_;  // in order
    last_due_ = due;
    queue_.push_back({due, std::move(copy)});
    ++counters_->delayed;
  }
  cv_.notify_all();
}

void ImpairedLink::send_loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    if (queue_.empty()) {
      cv_.wait(lock);
      continue;
    }
    const Clock::time_point due = queue_.front().due;
    if (Clock::now() < due) {
      cv_.wait_until(lock, due);
      continue;
    }
    std::vector<std::uint8_t> bytes = std::move(queue_.front().bytes);
    queue_.pop_front();
    lock.unlock();
    try {
      inner_->write(bytes);
    } catch (const LinkError& e) {
      lock.lock();
      sender_error_ = e.what();
      queue_.clear();
      continue;
    }
    lock.lock();
  }
}

std::size_t ImpairedLink::read(std::span<std::uint8_t> out, int timeout_ms) {
  rethrow_sender_error();
  const std::size_t n = inner_->read(out, timeout_ms);
  corrupt(out.first(n), counters_->corrupted_in);
  return n;
}

std::string ImpairedLink::describe() const { return inner_->describe() + " (impaired: " + p_.describe() + ")"; }

}  // namespace evtol::io
