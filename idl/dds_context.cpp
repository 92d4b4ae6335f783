#include "idl/dds_context.h"

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <set>

#include <tinyxml2.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "common/program_info.h"

namespace evtol::dds {

using namespace eprosima::fastdds::dds;

std::string default_profiles_file() {
  if (const char* env = std::getenv("EVTOL_DDS_PROFILES"); env && *env) return env;
  return (evtol::program::data_dir() / "config" / "dds" / "evtol_loopback.xml").string();
}

namespace {

void load_profiles_once(const std::string& file) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  if (loaded.count(file)) return;
  if (!std::filesystem::exists(file)) throw DdsError("DDS profiles file not found: " + file);
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS) {
    throw DdsError(file + ": line " + std::to_string(doc.ErrorLineNum()) + ": not well-formed XML: " + doc.ErrorStr());
  }
  if (DomainParticipantFactory::get_instance()->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK) {
    throw DdsError(file + ": Fast DDS could not load this XML profiles file (see the Fast DDS log above)");
  }
  loaded.insert(file);
}

}  // namespace

bool profile_is_secure(const std::string& profiles_file) {
  load_profiles_once(profiles_file);
  DomainParticipantQos qos;
  if (DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(kParticipantProfile, qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw DdsError(profiles_file + ": no participant profile '" + kParticipantProfile + "'");
  }
  for (const auto& p : qos.properties().properties()) {
    if (p.name() == "dds.sec.auth.plugin") return true;
  }
  return false;
}

Participant::Participant(const std::string& profiles_file, int domain_id, const std::string& name,
                         DomainParticipantListener* listener)
    : file_(profiles_file) {
  load_profiles_once(profiles_file);
  auto* factory = DomainParticipantFactory::get_instance();
  DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(kParticipantProfile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError(profiles_file + ": no participant profile '" + kParticipantProfile + "'");
  }
  qos.name(name);
  participant_ = factory->create_participant(static_cast<DomainId_t>(domain_id), qos, listener,
                                             listener ? StatusMask::none() : StatusMask::all());
  if (!participant_) {
    throw DdsError(profiles_file + ": could not create a participant in domain " + std::to_string(domain_id));
  }
  publisher_ = participant_->create_publisher(PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw DdsError("could not create a publisher and a subscriber");
}

Participant::~Participant() {
  if (!participant_) return;
  participant_->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

Topic* Participant::make_topic(const std::string& name, TypeSupport& type) {
  if (TopicDescription* existing = participant_->lookup_topicdescription(name)) {
    return dynamic_cast<Topic*>(existing);
  }
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("could not register type " + type.get_type_name());
  }
  Topic* t = participant_->create_topic(name, type.get_type_name(), TOPIC_QOS_DEFAULT);
  if (!t) throw DdsError("could not create topic " + name);
  return t;
}

std::uint64_t Participant::rejected_samples() const {
  std::uint64_t n = 0;
  for (const auto& [name, r] : rejected_) n += r->count();
  return n;
}

std::string Participant::last_rejection() const {
  std::string last;
  for (const auto& [name, r] : rejected_) {
    const std::string why = r->last_reason();
    if (!why.empty()) last = name + ": " + why;
  }
  return last;
}

DataWriter* Participant::writer(Topic* topic, const std::string& profile, DataWriterListener* listener) {
  return writer(topic, profile, listener, [](DataWriterQos&) {});
}

DataWriter* Participant::writer(Topic* topic, const std::string& profile, DataWriterListener* listener,
                                const std::function<void(DataWriterQos&)>& adjust) {
  DataWriterQos qos;
  if (publisher_->get_datawriter_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError(file_ + ": no writer profile '" + profile + "'");
  }
  qos.representation().m_value = {XCDR_DATA_REPRESENTATION};
  adjust(qos);
  DataWriter* w = publisher_->create_datawriter(topic, qos, listener);
  if (!w) throw DdsError(file_ + ": could not create a writer with profile '" + profile + "' on " + topic->get_name());
  return w;
}

DataReader* Participant::reader(Topic* topic, const std::string& profile, DataReaderListener* listener) {
  return reader(topic, profile, listener, [](DataReaderQos&) {});
}

DataWriter* Participant::deferred_writer(Topic* topic, const std::string& profile) {
  if (!deferred_publisher_) {
    PublisherQos pq = PUBLISHER_QOS_DEFAULT;
    pq.entity_factory().autoenable_created_entities = false;
    deferred_publisher_ = participant_->create_publisher(pq);
    if (!deferred_publisher_) throw DdsError(file_ + ": could not create a publisher for deferred writers");
  }
  DataWriterQos qos;
  if (deferred_publisher_->get_datawriter_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError(file_ + ": no writer profile '" + profile + "'");
  }
  qos.representation().m_value = {XCDR_DATA_REPRESENTATION};
  DataWriter* w = deferred_publisher_->create_datawriter(topic, qos, nullptr);
  if (!w) throw DdsError(file_ + ": could not create a writer with profile '" + profile + "' on " + topic->get_name());
  return w;
}

DataReader* Participant::reader(Topic* topic, const std::string& profile, DataReaderListener* listener,
                                const std::function<void(DataReaderQos&)>& adjust) {
  DataReaderQos qos;
  if (subscriber_->get_datareader_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError(file_ + ": no reader profile '" + profile + "'");
  }
  qos.type_consistency().representation.m_value = {XCDR_DATA_REPRESENTATION};
  adjust(qos);
  DataReader* r = subscriber_->create_datareader(topic, qos, listener);
  if (!r) throw DdsError(file_ + ": could not create a reader with profile '" + profile + "' on " +
                         topic->get_name());
  return r;
}

}  // namespace evtol::dds
