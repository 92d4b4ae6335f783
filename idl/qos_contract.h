#pragma once
// Why a peer's writer cannot feed one of our readers: DDS's request-offered rules
// (DDS 1.4, 2.2.3: durability, deadline, liveliness, reliability and ownership offered at
// least as strong as requested), the data representation (DDS-XTypes 1.3, 7.6.3.1.1: the
// writer's must be in the reader's list; Fast DDS 2.9 does not check it) and the type name
// (two names never match). Each reason names the policy, what the writer offers and what
// the contract asks (idl/README.md, "QoS contract"), so the sim can say which peer cannot
// match and why instead of the silence of an unmatched endpoint. Pure: no DDS entities.

#include <string>
#include <vector>

#include <fastdds/dds/publisher/qos/WriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace evtol::dds {

std::vector<std::string> writer_mismatches(const std::string& reader_type, const eprosima::fastdds::dds::DataReaderQos& requested,
                                           const std::string& writer_type, const eprosima::fastdds::dds::WriterQos& offered);

}  // namespace evtol::dds
