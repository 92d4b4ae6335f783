#pragma once
// The one place that knows how our processes join the DDS domain: topic names, QoS
// profile names (config/dds/*.xml) and a participant that owns what it creates.
//
// Topics "rt/evtol/<name>"; type names the IDL's scoped names ("evtol_msgs::msg::<Type>"),
// as every conforming IDL compiler registers them. Every reader and writer declares the
// contract's data representation, plain CDR (XCDR1): the profiles' XML cannot say it in
// Fast DDS 2.9, so the code sets it here, once.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "idl/sample_guard.h"

namespace evtol::dds {

inline constexpr const char* kSensorsTopic = "rt/evtol/sensors";
inline constexpr const char* kActuatorsTopic = "rt/evtol/actuators";
inline constexpr const char* kStateTopic = "rt/evtol/state";
inline constexpr const char* kPowertrainTopic = "rt/evtol/powertrain";  // only with a powertrain
inline constexpr const char* kSimControlTopic = "rt/evtol/sim_control";
inline constexpr const char* kSimStatusTopic = "rt/evtol/sim_status";

// Profile names every profiles file must define.
inline constexpr const char* kParticipantProfile = "evtol_participant";
inline constexpr const char* kSensorsWriter = "sensors_writer";
inline constexpr const char* kSensorsReader = "sensors_reader";
inline constexpr const char* kActuatorsWriter = "actuators_writer";
inline constexpr const char* kActuatorsReader = "actuators_reader";
inline constexpr const char* kStateWriter = "state_writer";
inline constexpr const char* kStateReader = "state_reader";
inline constexpr const char* kPowertrainWriter = "powertrain_writer";
inline constexpr const char* kPowertrainReader = "powertrain_reader";
inline constexpr const char* kControlWriter = "control_writer";
inline constexpr const char* kControlReader = "control_reader";
inline constexpr const char* kStatusWriter = "status_writer";
inline constexpr const char* kStatusReader = "status_reader";

// $EVTOL_DDS_PROFILES if set, else the loopback-only profile in the data folder
// (config/dds/evtol_loopback.xml under evtol::program::data_dir(): installed or source tree).
std::string default_profiles_file();

// Whether the profiles file's participant profile turns on DDS Security (an
// authentication plugin; deploy/dds_security.sh writes such files).
bool profile_is_secure(const std::string& profiles_file);

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Participant {
 public:
  // Loads the profiles file (once per process) and joins `domain_id` with the
  // participant profile, named `name` (other peers see this name). Throws DdsError
  // naming the file or profile on failure.
  Participant(const std::string& profiles_file, int domain_id, const std::string& name,
              eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  // The topic of a generated type, its type support wrapped in GuardedType (sample_guard.h):
  // a sample that is not one of the contract's is refused and counted, never thrown.
  template <class PubSubType>
  eprosima::fastdds::dds::Topic* topic(const std::string& topic_name) {
    auto& rejected = rejected_[topic_name];
    if (!rejected) rejected = std::make_shared<RejectedSamples>(topic_name);
    eprosima::fastdds::dds::TypeSupport type(new GuardedType<PubSubType>(rejected));
    return make_topic(topic_name, type);
  }

  // Samples refused on a topic this participant made (0 for another name).
  std::uint64_t rejected_samples(const std::string& topic_name) const {
    const auto it = rejected_.find(topic_name);
    return it == rejected_.end() ? 0 : it->second->count();
  }
  // Every refusal of every topic, and the last reason (empty when none).
  std::uint64_t rejected_samples() const;
  std::string last_rejection() const;

  eprosima::fastdds::dds::DataWriter* writer(eprosima::fastdds::dds::Topic* topic, const std::string& profile,
                                             eprosima::fastdds::dds::DataWriterListener* listener = nullptr);
  // The profile's QoS changed by `adjust` first (e.g. a controller's ownership strength).
  eprosima::fastdds::dds::DataWriter* writer(eprosima::fastdds::dds::Topic* topic, const std::string& profile,
                                             eprosima::fastdds::dds::DataWriterListener* listener,
                                             const std::function<void(eprosima::fastdds::dds::DataWriterQos&)>& adjust);
  eprosima::fastdds::dds::DataReader* reader(eprosima::fastdds::dds::Topic* topic, const std::string& profile,
                                             eprosima::fastdds::dds::DataReaderListener* listener = nullptr);
  // A writer made now but not enabled: no peer discovers it until its enable() (from any
  // thread; Fast DDS's entity enable is thread-safe, where making endpoints from two
  // threads at once through the XML profiles is not). An adapter's command writer that
  // appears only once its controller has answered (io_adapters/nodes/hil_bridge.h).
  eprosima::fastdds::dds::DataWriter* deferred_writer(eprosima::fastdds::dds::Topic* topic, const std::string& profile);
  // The profile's QoS changed by `adjust` first (e.g. a recorder's deeper history).
  eprosima::fastdds::dds::DataReader* reader(eprosima::fastdds::dds::Topic* topic, const std::string& profile,
                                             eprosima::fastdds::dds::DataReaderListener* listener,
                                             const std::function<void(eprosima::fastdds::dds::DataReaderQos&)>& adjust);

  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_; }
  const std::string& profiles_file() const { return file_; }

 private:
  eprosima::fastdds::dds::Topic* make_topic(const std::string& name, eprosima::fastdds::dds::TypeSupport& type);

  std::string file_;
  std::map<std::string, std::shared_ptr<RejectedSamples>> rejected_;  // by topic name
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Publisher* deferred_publisher_ = nullptr;  // autoenable off
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
};

}  // namespace evtol::dds
