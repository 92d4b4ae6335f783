#include "sim_core/node/peer_list.h"

#include <algorithm>
#include <sstream>

#include <spdlog/spdlog.h>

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
