#pragma once
// The other participants in the domain, by name, for SimStatus.peers and the log. With DDS
// Security on, a participant counts once it is both discovered and authenticated: Fast DDS
// reports the discovery of a participant that then fails authentication (one with an
// identity from another CA, or none) too, and such a peer is refused, not joined.
// The writers peers announce on the topics this node reads are checked against the
// contract (idl/qos_contract.h): one that cannot match (a QoS too weak, another data
// representation or type name) is logged once, naming the peer, and listed in
// mismatches() for SimStatus; DDS itself only leaves such endpoints unmatched.

#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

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
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  std::vector<std::string> names();  // sorted

  // A topic this node reads, its type name and the reader's QoS.
  void watch(const std::string& topic, const std::string& type, const eprosima::fastdds::dds::DataReaderQos& requested);
  // "<peer>: <topic>: <reasons>" for each peer writer that cannot match, sorted.
  std::vector<std::string> mismatches();
  // The name of the participant a writer belongs to ("" before its discovery), and its
  // ownership strength.
  std::string writer_owner(const eprosima::fastrtps::rtps::GUID_t& writer, std::uint32_t* strength = nullptr);

 private:
  struct Watched {
    std::string type;
    eprosima::fastdds::dds::DataReaderQos requested;
  };
  struct Writer {
    std::string participant, topic, type;
    eprosima::fastdds::dds::WriterQos offered;
  };
  void join(const std::string& key);           // under mutex_
  void check(const std::string& writer_key);  // under mutex_
  std::mutex mutex_;
  bool secure_ = false;
  std::map<std::string, std::string> peers_, seen_;  // GUID -> name: counted, discovered
  std::set<std::string> authorized_;
  std::map<std::string, Watched> watched_;       // by topic
  std::map<std::string, Writer> writers_;        // peer writers by GUID
  std::map<std::string, std::string> mismatch_;  // writer GUID -> the line reported
};

}  // namespace evtol
