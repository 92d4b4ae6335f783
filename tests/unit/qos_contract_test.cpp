// The request-offered checks of idl/qos_contract.h against the sim's own reader profiles.
#include "idl/qos_contract.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastrtps/attributes/SubscriberAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <gtest/gtest.h>

#include "idl/dds_context.h"

namespace evtol::dds {
namespace {

using namespace eprosima::fastdds::dds;

// The sim's actuator reader QoS as the shipped profiles give it (the XML is the contract's
// source), with the representation the code adds (idl/dds_context.cpp).
DataReaderQos actuators_reader() {
  auto* f = DomainParticipantFactory::get_instance();
  EXPECT_EQ(f->load_XML_profiles_file(std::string(EVTOL_SOURCE_DIR) + "/config/dds/evtol_loopback.xml"),
            ReturnCode_t::RETCODE_OK);
  eprosima::fastrtps::SubscriberAttributes attr;
  EXPECT_EQ(eprosima::fastrtps::xmlparser::XMLProfileManager::fillSubscriberAttributes(kActuatorsReader, attr),
            eprosima::fastrtps::xmlparser::XMLP_ret::XML_OK);
  DataReaderQos q;
  q.reliability().kind = attr.qos.m_reliability.kind;
  q.durability().kind = attr.qos.m_durability.kind;
  q.liveliness() = attr.qos.m_liveliness;
  q.deadline() = attr.qos.m_deadline;
  q.type_consistency().representation.m_value = {XCDR_DATA_REPRESENTATION};
  return q;
}

const std::string kType = "evtol_msgs::msg::ActuatorCommand";

WriterQos documented_writer() {  // a vendor's defaults plus what idl/README.md asks of a controller
  WriterQos w;
  w.m_reliability.kind = RELIABLE_RELIABILITY_QOS;
  w.m_liveliness.lease_duration = eprosima::fastrtps::Duration_t(1, 0);
  w.m_deadline.period = eprosima::fastrtps::Duration_t(0, 250000000);
  return w;
}

TEST(QosContract, TheDocumentedControllerWriterMatches) {
  EXPECT_TRUE(writer_mismatches(kType, actuators_reader(), kType, documented_writer()).empty());
}

TEST(QosContract, EachUnmetSettingIsNamed) {
  const DataReaderQos r = actuators_reader();
  WriterQos w = documented_writer();
  w.m_liveliness.lease_duration = eprosima::fastrtps::c_TimeInfinite;  // Cyclone's default writer
  w.m_deadline.period = eprosima::fastrtps::c_TimeInfinite;              // (both)
  auto why = writer_mismatches(kType, r, kType, w);
  ASSERT_EQ(why.size(), 2u);
  EXPECT_EQ(why[0], "deadline infinite, needs 0.250 s or shorter");
  EXPECT_EQ(why[1], "liveliness lease infinite, needs 1.000 s or shorter");

  w = documented_writer();
  w.m_reliability.kind = BEST_EFFORT_RELIABILITY_QOS;
  w.representation.m_value = {XCDR2_DATA_REPRESENTATION};
  why = writer_mismatches(kType, r, "evtol_msgs::msg::dds_::ActuatorCommand_", w);
  ASSERT_EQ(why.size(), 3u);
  EXPECT_EQ(why[0], "type 'evtol_msgs::msg::dds_::ActuatorCommand_', the contract's is 'evtol_msgs::msg::ActuatorCommand'");
  EXPECT_EQ(why[1], "reliability BEST_EFFORT, needs RELIABLE");
  EXPECT_EQ(why[2], "data representation XCDR2, needs one of XCDR1");
}

TEST(QosContract, DurabilityAndDeadlineAreRequestOffered) {
  DataReaderQos r;
  r.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
  r.deadline().period = eprosima::fastrtps::Duration_t(0, 100000000);
  WriterQos w;  // infinite deadline
  w.m_durability.kind = VOLATILE_DURABILITY_QOS;
  const auto why = writer_mismatches(kType, r, kType, w);
  ASSERT_EQ(why.size(), 2u);
  EXPECT_EQ(why[0], "durability VOLATILE, needs TRANSIENT_LOCAL or stronger");
  EXPECT_EQ(why[1], "deadline infinite, needs 0.100 s or shorter");
}

// A profiles file that is not well-formed XML is refused naming its line (Fast DDS's loader
// says only that it failed).
TEST(DdsProfiles, MalformedXmlIsRefusedNamingTheLine) {
  const std::string file = ::testing::TempDir() + "evtol_bad_profiles_" + std::to_string(::getpid()) + ".xml";
  std::ofstream(file) << "<?xml version=\"1.0\"?>\n<dds>\n <profiles>\n  <participant profile_name=\"x\">\n"
                         " </profiles>\n</dds>\n";
  std::string what;
  try {
    dds::Participant p(file, 0, "bad_profiles");
  } catch (const dds::DdsError& e) {
    what = e.what();
  }
  std::remove(file.c_str());
  EXPECT_EQ(what.rfind(file + ": line 4: not well-formed XML: ", 0), 0u) << what;
}

}  // namespace
}  // namespace evtol::dds
