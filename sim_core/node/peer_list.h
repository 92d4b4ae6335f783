#pragma once
// The other participants in the domain, by name, for SimStatus.peers and the log. With DDS
// Security on, a participant counts once it is both discovered and authenticated: Fast DDS
// reports the discovery of a participant that then fails authentication (one with an
// identity from another CA, or none) too, and such a peer is refused, not joined.

#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

namespace evtol {

class PeerList : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void set_secure(bool secure) { secure_ = secure; }
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
#if HAVE_SECURITY
  void onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant*,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;
#endif
  std::vector<std::string> names();  // sorted

 private:
  void join(const std::string& key);  // under mutex_
  std::mutex mutex_;
  bool secure_ = false;
  std::map<std::string, std::string> peers_, seen_;  // GUID -> name: counted, discovered
  std::set<std::string> authorized_;
};

}  // namespace evtol
