#include "idl/qos_contract.h"

#include <algorithm>
#include <cstdio>

namespace evtol::dds {
namespace {

using namespace eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;

std::string seconds(const Duration_t& d) {
  if (d == eprosima::fastrtps::c_TimeInfinite) return "infinite";
  char b[32];
  std::snprintf(b, sizeof b, "%.3f s", static_cast<double>(d.seconds) + static_cast<double>(d.nanosec) * 1e-9);
  return b;
}

const char* name(DurabilityQosPolicyKind k) {
  switch (k) {
    case VOLATILE_DURABILITY_QOS: return "VOLATILE";
    case TRANSIENT_LOCAL_DURABILITY_QOS: return "TRANSIENT_LOCAL";
    case TRANSIENT_DURABILITY_QOS: return "TRANSIENT";
    case PERSISTENT_DURABILITY_QOS: return "PERSISTENT";
  }
  return "?";
}

const char* name(LivelinessQosPolicyKind k) {
  switch (k) {
    case AUTOMATIC_LIVELINESS_QOS: return "AUTOMATIC";
    case MANUAL_BY_PARTICIPANT_LIVELINESS_QOS: return "MANUAL_BY_PARTICIPANT";
    case MANUAL_BY_TOPIC_LIVELINESS_QOS: return "MANUAL_BY_TOPIC";
  }
  return "?";
}

const char* name(DataRepresentationId_t r) {
  switch (r) {
    case XCDR_DATA_REPRESENTATION: return "XCDR1";
    case XML_DATA_REPRESENTATION: return "XML";
    case XCDR2_DATA_REPRESENTATION: return "XCDR2";
  }
  return "?";
}

}  // namespace

std::vector<std::string> writer_mismatches(const std::string& reader_type, const DataReaderQos& requested,
                                           const std::string& writer_type, const WriterQos& offered) {
  std::vector<std::string> why;
  if (writer_type != reader_type) {
    why.push_back("type '" + writer_type + "', the contract's is '" + reader_type + "'");
  }
  if (offered.m_durability.kind < requested.durability().kind) {
    why.push_back(std::string("durability ") + name(offered.m_durability.kind) + ", needs " +
                  name(requested.durability().kind) + " or stronger");
  }
  if (requested.deadline().period < offered.m_deadline.period) {
    why.push_back("deadline " + seconds(offered.m_deadline.period) + ", needs " + seconds(requested.deadline().period) +
                  " or shorter");
  }
  if (offered.m_liveliness.kind < requested.liveliness().kind) {
    why.push_back(std::string("liveliness ") + name(offered.m_liveliness.kind) + ", needs " +
                  name(requested.liveliness().kind) + " or stronger");
  }
  if (requested.liveliness().lease_duration < offered.m_liveliness.lease_duration) {
    why.push_back("liveliness lease " + seconds(offered.m_liveliness.lease_duration) + ", needs " +
                  seconds(requested.liveliness().lease_duration) + " or shorter");
  }
  if (offered.m_reliability.kind == BEST_EFFORT_RELIABILITY_QOS &&
      requested.reliability().kind == RELIABLE_RELIABILITY_QOS) {
    why.push_back("reliability BEST_EFFORT, needs RELIABLE");
  }
  if (offered.m_ownership.kind != requested.ownership().kind) {
    why.push_back(std::string("ownership ") + (offered.m_ownership.kind == SHARED_OWNERSHIP_QOS ? "SHARED" : "EXCLUSIVE") +
                  ", needs " + (requested.ownership().kind == SHARED_OWNERSHIP_QOS ? "SHARED" : "EXCLUSIVE"));
  }
  // The writer uses the first representation it lists (XCDR1 when it lists none).
  const auto& wanted = requested.type_consistency().representation.m_value;
  const DataRepresentationId_t used =
      offered.representation.m_value.empty() ? XCDR_DATA_REPRESENTATION : offered.representation.m_value.front();
  if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), used) == wanted.end()) {
    std::string list;
    for (const DataRepresentationId_t r : wanted) list += (list.empty() ? "" : ", ") + std::string(name(r));
    why.push_back(std::string("data representation ") + name(used) + ", needs one of " + list);
  }
  return why;
}

}  // namespace evtol::dds
