#pragma once
// The sim's ActuatorCommand reader listener. It runs on Fast DDS's threads and only queues:
// the newest command for this vehicle (with its arrival time and a sequence number), which
// frames have been answered (a ring of the last 64), late answers, and the set of live
// controllers; the node's loop waits on it and acts.
// A controller of this vehicle is a writer that is alive (DDS liveliness) and has sent at
// least one command for this vehicle_id: on a domain shared by several vehicles, another
// vehicle's controller is not ours, and an adapter whose autopilot has not answered yet is
// not a controller.
// A sample refused while taking (idl/sample_guard.h) is put on its writer in the sim's
// RejectionTable (idl/refusal_scope.h).

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <iterator>
#include <mutex>
#include <utility>
#include <optional>
#include <set>

#include <fastdds/dds/core/status/LivelinessChangedStatus.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "evtol_msgs/actuator_command.h"
#include "idl/refusal_scope.h"
#include "sim_core/node/frame_clock.h"
#include "sim_core/node/rejection_table.h"

namespace evtol {

struct ReceivedCommand {
  evtol_msgs::msg::ActuatorCommand command;
  eprosima::fastrtps::rtps::InstanceHandle_t writer;  // who sent it (the owner: exclusive ownership)
  std::int64_t received_ns = 0;
  std::uint64_t sequence = 0;
};

class CommandInbox : public eprosima::fastdds::dds::DataReaderListener {
 public:
  CommandInbox(std::uint32_t vehicle, RejectionTable& rejections) : vehicle_(vehicle), rejections_(rejections) {}

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    evtol_msgs::msg::ActuatorCommand c;
    eprosima::fastdds::dds::SampleInfo info;
    const std::string topic = reader->get_topicdescription()->get_name();
    const auto refused = [&](const eprosima::fastrtps::rtps::InstanceHandle_t& writer, std::uint64_t n,
                             const std::string& why) { rejections_.add(topic, writer, n, why); };
    while (dds::take_next_sample_noting_refusals(reader, &c, &info, refused) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard<std::mutex> lock(mutex_);
      if (c.vehicle_id() != vehicle_) {  // another vehicle's: not ours, counted for the sim's messages
        ++other_vehicle_;
        last_other_vehicle_ = c.vehicle_id();
        continue;
      }
      if (ours_.insert(info.publication_handle).second) recount();
      // Late: the first answer to a frame that is already over. Repeated answers to a frame
      // (a controller answers each republished frame while the sim holds) are not late.
      const std::uint64_t slot = c.answers_frame() % kAnsweredRing;
      if (c.answers_frame() < frame_now_ && answered_[slot] != c.answers_frame() + 1) ++late_;
      latest_.command = c;
      latest_.writer = info.publication_handle;
      latest_.received_ns = monotonic_ns();
      latest_.sequence = ++sequence_;
      answered_[slot] = c.answers_frame() + 1;
      cv_.notify_all();
    }
  }
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader*, const eprosima::fastdds::dds::LivelinessChangedStatus& s) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (s.alive_count_change > 0) alive_writers_.insert(s.last_publication_handle);
    if (s.alive_count_change < 0) alive_writers_.erase(s.last_publication_handle);
    recount();
  }
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*, const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (s.current_count_change < 0) {
      alive_writers_.erase(s.last_publication_handle);
      ours_.erase(s.last_publication_handle);
    }
    recount();
  }

  // Waits (for idle frames) until the set of controllers changes or deadline_ns; never
  // wakes for commands, so a held or paused sim does not spin on unread answers.
  void wait_presence_change(std::uint64_t generation, std::int64_t deadline_ns) {
    std::unique_lock<std::mutex> lock(mutex_);
    const std::int64_t wait = std::max<std::int64_t>(0, deadline_ns - monotonic_ns());
    cv_.wait_for(lock, std::chrono::nanoseconds(wait), [&] { return presence_generation_ != generation; });
  }
  std::uint64_t presence_generation() {
    std::lock_guard<std::mutex> lock(mutex_);
    return presence_generation_;
  }
  std::uint64_t sequence() {
    std::lock_guard<std::mutex> lock(mutex_);
    return sequence_;
  }

  // Waits until a command newer than `after` arrives, or deadline_ns passes, or the
  // writer set changes; returns the newest command if it is newer than `after`.
  std::optional<ReceivedCommand> wait_newer(std::uint64_t after, std::int64_t deadline_ns) {
    std::unique_lock<std::mutex> lock(mutex_);
    const int alive0 = alive_;
    const std::int64_t wait = std::max<std::int64_t>(0, deadline_ns - monotonic_ns());
    cv_.wait_for(lock, std::chrono::nanoseconds(wait),
                 [&] { return sequence_ > after || alive_ != alive0; });
    if (sequence_ > after) return latest_;
    return std::nullopt;
  }
  std::optional<ReceivedCommand> newest_if_newer(std::uint64_t after) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (sequence_ > after) return latest_;
    return std::nullopt;
  }
  bool answered(std::uint64_t frame) {
    std::lock_guard<std::mutex> lock(mutex_);
    return answered_[frame % kAnsweredRing] == frame + 1;
  }
  void set_frame(std::uint64_t f) {
    std::lock_guard<std::mutex> lock(mutex_);
    frame_now_ = f;
  }
  void reset_frames() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::fill(std::begin(answered_), std::end(answered_), 0);
    frame_now_ = 0;
  }
  bool present() {
    std::lock_guard<std::mutex> lock(mutex_);
    return alive_ > 0;
  }
  int alive() {
    std::lock_guard<std::mutex> lock(mutex_);
    return alive_;
  }
  std::uint64_t late() {
    std::lock_guard<std::mutex> lock(mutex_);
    return late_;
  }
  // Commands seen for other vehicles (ignored), and the last one's vehicle_id.
  std::pair<std::uint64_t, std::uint32_t> other_vehicle() {
    std::lock_guard<std::mutex> lock(mutex_);
    return {other_vehicle_, last_other_vehicle_};
  }

 private:
  static constexpr std::size_t kAnsweredRing = 64;
  std::uint32_t vehicle_;
  RejectionTable& rejections_;
  std::mutex mutex_;
  std::condition_variable cv_;
  ReceivedCommand latest_;
  std::uint64_t sequence_ = 0, late_ = 0, frame_now_ = 0, presence_generation_ = 0;
  std::uint64_t answered_[kAnsweredRing] = {};
  std::set<eprosima::fastrtps::rtps::InstanceHandle_t> alive_writers_, ours_;
  int alive_ = 0;  // alive writers that have commanded this vehicle
  std::uint64_t other_vehicle_ = 0;
  std::uint32_t last_other_vehicle_ = 0;

  void recount() {  // under mutex_
    int n = 0;
    for (const auto& h : alive_writers_) n += static_cast<int>(ours_.count(h));
    if (n != alive_) {
      alive_ = n;
      ++presence_generation_;
      cv_.notify_all();
    }
  }
};

}  // namespace evtol
