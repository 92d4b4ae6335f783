// The bad wire on purpose (io_adapters/link/impaired_link.h) against a link that records what
// reached it: drops at the rate asked, bit flips at the rate asked and counted, delays in
// order and never early, the same seed the same impairments, and settings out of range refused.
#include "io_adapters/link/impaired_link.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace evtol::io {
namespace {

class RecordingLink : public ByteLink {
 public:
  struct Shared {
    std::mutex mutex;
    std::vector<std::vector<std::uint8_t>> writes;
    std::vector<std::chrono::steady_clock::time_point> at;
  };
  explicit RecordingLink(std::shared_ptr<Shared> s) : s_(std::move(s)) {}
  void write(std::span<const std::uint8_t> bytes) override {
    std::lock_guard<std::mutex> lock(s_->mutex);
    s_->writes.emplace_back(bytes.begin(), bytes.end());
    s_->at.push_back(std::chrono::steady_clock::now());
  }
  std::size_t read(std::span<std::uint8_t> out, int) override {
    for (auto& b : out) b = 0x55;
    return out.size();
  }
  std::string describe() const override { return "recording"; }

 private:
  std::shared_ptr<Shared> s_;
};

std::vector<std::uint8_t> message(int i) { return std::vector<std::uint8_t>(100, static_cast<std::uint8_t>(i)); }

TEST(ImpairedLink, DropsAndCorruptsAtTheRatesAskedAndSaysSo) {
  auto shared = std::make_shared<RecordingLink::Shared>();
  auto counters = std::make_shared<ImpairmentCounters>();
  LinkImpairment p;
  p.drop = 0.1;
  p.corrupt = 0.01;
  p.seed = 3;
  ImpairedLink link(std::make_unique<RecordingLink>(shared), p, counters);
  const int n = 5000;
  for (int i = 0; i < n; ++i) link.write(message(i));
  const double delivered = static_cast<double>(shared->writes.size());
  EXPECT_NEAR((n - delivered) / n, 0.1, 4.0 * std::sqrt(0.1 * 0.9 / n));
  EXPECT_EQ(counters->dropped.load(), static_cast<std::uint64_t>(n) - shared->writes.size());
  std::uint64_t flipped = 0;
  // Count bytes that differ from their message's fill value: one flipped bit each.
  for (std::size_t k = 0; k < shared->writes.size(); ++k) {
    const auto& w = shared->writes[k];
    std::vector<int> counts(256, 0);
    for (std::uint8_t b : w) ++counts[b];
    const int fill = static_cast<int>(std::max_element(counts.begin(), counts.end()) - counts.begin());
    for (std::uint8_t b : w) {
      if (b != fill) {
        ++flipped;
        EXPECT_EQ(__builtin_popcount(static_cast<unsigned>(b ^ fill)), 1);
      }
    }
  }
  EXPECT_EQ(flipped, counters->corrupted_out.load());
  const double bytes = delivered * 100.0;
  EXPECT_NEAR(static_cast<double>(flipped) / bytes, 0.01, 4.0 * std::sqrt(0.01 * 0.99 / bytes));
  // Reads are corrupted the same way.
  std::vector<std::uint8_t> in(10000);
  link.read(in, 0);
  EXPECT_GT(counters->corrupted_in.load(), 50u);
  EXPECT_NE(counters->describe().find("writes"), std::string::npos);
}

TEST(ImpairedLink, DelaysInOrderAndNeverEarly) {
  auto shared = std::make_shared<RecordingLink::Shared>();
  auto counters = std::make_shared<ImpairmentCounters>();
  LinkImpairment p;
  p.latency_ms = 20.0;
  p.jitter_ms = 15.0;
  std::vector<std::chrono::steady_clock::time_point> sent;
  {
    ImpairedLink link(std::make_unique<RecordingLink>(shared), p, counters);
    for (int i = 0; i < 50; ++i) {
      sent.push_back(std::chrono::steady_clock::now());
      link.write(message(i));
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    for (int i = 0; i < 200; ++i) {
      {
        std::lock_guard<std::mutex> lock(shared->mutex);
        if (shared->writes.size() == 50) break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  ASSERT_EQ(shared->writes.size(), 50u);
  for (std::size_t i = 0; i < 50; ++i) {
    EXPECT_EQ(shared->writes[i][0], static_cast<std::uint8_t>(i)) << "in order";
    EXPECT_GE(shared->at[i] - sent[i], std::chrono::milliseconds(5)) << "the shortest delay is 20 - 15 ms";
  }
  EXPECT_EQ(counters->delayed.load(), 50u);
}

TEST(ImpairedLink, TheSameSeedGivesTheSameImpairments) {
  const auto run = [] {
    auto shared = std::make_shared<RecordingLink::Shared>();
    LinkImpairment p;
    p.drop = 0.2;
    p.corrupt = 0.02;
    p.seed = 11;
    ImpairedLink link(std::make_unique<RecordingLink>(shared), p, std::make_shared<ImpairmentCounters>());
    for (int i = 0; i < 300; ++i) link.write(message(i));
    return shared->writes;
  };
  EXPECT_EQ(run(), run());
}

TEST(ImpairedLink, SettingsOutOfRangeAreRefusedNamingTheOption) {
  LinkImpairment p;
  p.latency_ms = 5.0;
  p.jitter_ms = 10.0;
  try {
    check_impairment(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--impair-jitter-ms"), std::string::npos);
  }
  p = {};
  p.drop = 1.5;
  EXPECT_THROW(check_impairment(p), std::invalid_argument);
}

}  // namespace
}  // namespace evtol::io
