#include "sim_core/node/peer_list.h"

#include <algorithm>
#include <sstream>

#include <spdlog/spdlog.h>

#include "idl/qos_contract.h"

namespace evtol {
namespace {
std::string guid_key(const eprosima::fastrtps::rtps::GUID_t& guid) {
  std::ostringstream key;
  key << guid;
  return key.str();
}
}  // namespace

void PeerList::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                        eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) {
  using Info = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
  const std::string key = guid_key(info.info.m_guid);
  std::lock_guard<std::mutex> lock(mutex_);
  if (info.status == Info::DISCOVERED_PARTICIPANT || info.status == Info::CHANGED_QOS_PARTICIPANT) {
    seen_[key] = info.info.m_participantName.to_string();
    if (!secure_ || authorized_.count(key)) join(key);
  } else {
    auto it = peers_.find(key);
    if (it != peers_.end()) {
      spdlog::info("peer left: {}", it->second);
      peers_.erase(it);
    }
    seen_.erase(key);
    authorized_.erase(key);
  }
}

#if HAVE_SECURITY
void PeerList::onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant*,
                                           eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) {
  using Info = eprosima::fastrtps::rtps::ParticipantAuthenticationInfo;
  const std::string key = guid_key(info.guid);
  std::lock_guard<std::mutex> lock(mutex_);
  if (info.status == Info::AUTHORIZED_PARTICIPANT) {
    authorized_.insert(key);
    if (seen_.count(key)) join(key);
  } else {
    const auto it = seen_.find(key);
    spdlog::warn("peer refused: {}: it failed DDS Security authentication", it != seen_.end() ? it->second : key);
  }
}
#endif

void PeerList::on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                      eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) {
  using Info = eprosima::fastrtps::rtps::WriterDiscoveryInfo;
  const std::string key = guid_key(info.info.guid());
  std::lock_guard<std::mutex> lock(mutex_);
  if (info.status == Info::REMOVED_WRITER) {
    writers_.erase(key);
    mismatch_.erase(key);
    return;
  }
  const eprosima::fastrtps::rtps::GUID_t participant(info.info.guid().guidPrefix,
                                                     eprosima::fastrtps::rtps::c_EntityId_RTPSParticipant);
  writers_[key] = Writer{guid_key(participant), info.info.topicName().to_string(), info.info.typeName().to_string(),
                         info.info.m_qos};
  check(key);
}

void PeerList::watch(const std::string& topic, const std::string& type,
                     const eprosima::fastdds::dds::DataReaderQos& requested) {
  std::lock_guard<std::mutex> lock(mutex_);
  watched_[topic] = Watched{type, requested};
  for (const auto& [key, w] : writers_) {
    if (w.topic == topic) check(key);
  }
}

void PeerList::check(const std::string& writer_key) {
  const Writer& w = writers_.at(writer_key);
  const auto topic = watched_.find(w.topic);
  if (topic == watched_.end()) return;
  const std::vector<std::string> why =
      dds::writer_mismatches(topic->second.type, topic->second.requested, w.type, w.offered);
  if (why.empty()) {
    mismatch_.erase(writer_key);
    return;
  }
  const auto peer = seen_.find(w.participant);
  std::string line = (peer != seen_.end() ? peer->second : w.participant) + ": " + w.topic + ": ";
  for (std::size_t i = 0; i < why.size(); ++i) line += (i ? "; " : "") + why[i];
  auto& reported = mismatch_[writer_key];
  if (reported != line) spdlog::warn("peer writer cannot match: {}", line);
  reported = line;
}

std::string PeerList::writer_owner(const eprosima::fastrtps::rtps::GUID_t& writer, std::uint32_t* strength) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto w = writers_.find(guid_key(writer));
  if (w == writers_.end()) return {};
  if (strength) *strength = w->second.offered.m_ownershipStrength.value;
  const auto peer = seen_.find(w->second.participant);
  return peer != seen_.end() ? peer->second : w->second.participant;
}

std::vector<std::string> PeerList::mismatches() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> v;
  for (const auto& [k, line] : mismatch_) v.push_back(line);
  std::sort(v.begin(), v.end());
  return v;
}

std::vector<std::string> PeerList::names() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> v;
  for (const auto& [k, n] : peers_) v.push_back(n);
  std::sort(v.begin(), v.end());
  return v;
}

void PeerList::join(const std::string& key) {
  const bool is_new = peers_.find(key) == peers_.end();
  peers_[key] = seen_[key];
  if (is_new) spdlog::info("peer joined: {}", peers_[key]);
}

}  // namespace evtol
