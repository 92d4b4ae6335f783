// Our MAVLink v2 codec (io_adapters/mavlink) against the published golden frames
// (tests/validation/data/mavlink_golden_frames.txt, a copy of ../shared/specs/mavlink_golden_frames.txt,
// made with an independent implementation:
// node-mavlink, see ../shared/specs/node_mavlink_notes.md): byte for byte on encode,
// field for field on decode; and the parser's robustness.

#include "io_adapters/mavlink/frame.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io_adapters/mavlink/crc.h"

namespace evtol::mavlink {
namespace {

// name -> frame bytes, from the golden file ("NAME ... (N bytes): FD 09 ...").
std::vector<std::pair<std::string, std::vector<std::uint8_t>>> golden() {
  std::ifstream f(std::string(EVTOL_SOURCE_DIR) + "/tests/validation/data/mavlink_golden_frames.txt");
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> out;
  for (std::string line; std::getline(f, line);) {
    const auto colon = line.find("): ");
    if (colon == std::string::npos) continue;
    std::istringstream hex(line.substr(colon + 3));
    std::vector<std::uint8_t> bytes;
    for (std::string b; hex >> b;) bytes.push_back(static_cast<std::uint8_t>(std::stoul(b, nullptr, 16)));
    out.push_back({line.substr(0, line.find(' ')), bytes});
  }
  if (out.size() != 4) throw std::runtime_error("tests/validation/data/mavlink_golden_frames.txt: expected 4 frames");
  return out;
}

const std::vector<std::uint8_t>& frame_of(const std::string& name) {
  static const auto g = golden();
  for (const auto& [n, b] : g) {
    if (n == name) return b;
  }
  throw std::runtime_error("no golden frame " + name);
}

TEST(MavlinkCodec, CrcIsMcrf4xx) {
  // CRC-16/MCRF4XX check value (the CRC catalogue): "123456789" -> 0x6F91.
  const std::string s = "123456789";
  EXPECT_EQ(crc_x25(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(s.data()), s.size())), 0x6F91);
}

TEST(MavlinkCodec, CrcExtraFromTheDefinitions) {
  // The values the MAVLink generator gives for common.xml.
  EXPECT_EQ(heartbeat().crc_extra, 50);
  EXPECT_EQ(system_time().crc_extra, 137);
  EXPECT_EQ(hil_actuator_controls().crc_extra, 47);
  EXPECT_EQ(hil_sensor().crc_extra, 108);
  EXPECT_EQ(hil_gps().crc_extra, 124);
  EXPECT_EQ(command_long().crc_extra, 152);  // common.xml, as the official generated headers say
  EXPECT_EQ(command_ack().crc_extra, 143);
  EXPECT_EQ(hil_state_quaternion().crc_extra, 4);
  EXPECT_EQ(hil_rc_inputs_raw().crc_extra, 54);
  EXPECT_EQ(hil_actuator_controls().payload_length, 81);
  EXPECT_EQ(hil_sensor().payload_length, 65);  // 64 + the id extension
  EXPECT_EQ(hil_gps().payload_length, 39);
  EXPECT_EQ(hil_state_quaternion().payload_length, 64);
}

TEST(MavlinkCodec, EncodesTheGoldenFramesByteForByte) {
  Message hb(heartbeat());
  hb.set("type", 2);
  hb.set("autopilot", 12);
  hb.set("base_mode", 0x81);
  hb.set("custom_mode", 0);
  hb.set("system_status", 4);
  hb.set("mavlink_version", 3);
  EXPECT_EQ(encode_v2(hb, 0, 1, 1), frame_of("HEARTBEAT"));

  Message ac(hil_actuator_controls());
  ac.set_u64("time_usec", 1000000);
  ac.set("controls", 0.5, 0);
  ac.set("mode", 129);
  ac.set_u64("flags", 1);
  EXPECT_EQ(encode_v2(ac, 1, 1, 1), frame_of("HIL_ACTUATOR_CONTROLS"));

  Message st(system_time());
  EXPECT_EQ(encode_v2(st, 3, 1, 1), frame_of("SYSTEM_TIME")) << "all zero: truncated to one byte";
}

TEST(MavlinkCodec, DecodesTheGoldenFramesAndReencodesThem) {
  Parser parser;
  for (const char* name : {"HEARTBEAT", "HIL_ACTUATOR_CONTROLS", "HIL_SENSOR", "SYSTEM_TIME"}) {
    const auto& bytes = frame_of(name);
    const auto frames = parser.push(bytes);
    ASSERT_EQ(frames.size(), 1u) << name;
    const ParsedFrame& f = frames[0];
    EXPECT_EQ(f.message.def().name, name);
    EXPECT_EQ(encode_v2(f.message, f.header.sequence, f.header.system_id, f.header.component_id), bytes) << name;
  }
  EXPECT_EQ(parser.stats().frames, 4u);
  EXPECT_EQ(parser.stats().crc_errors, 0u);
  // HIL_SENSOR: truncated on the wire (the id extension and trailing zeros), zero-filled here.
  const auto s = Parser().push(frame_of("HIL_SENSOR"));
  ASSERT_EQ(s.size(), 1u);
  const Message& m = s[0].message;
  EXPECT_LT(s[0].header.payload_length, hil_sensor().payload_length);
  EXPECT_EQ(m.get_u64("time_usec"), 1000000u);
  EXPECT_FLOAT_EQ(static_cast<float>(m.get("zacc")), -9.80665f);
  EXPECT_EQ(m.get("id"), 0.0);
  std::printf("  HIL_SENSOR: acc %.5f %.5f %.5f gyro %.3f %.3f %.3f mag %.3f %.3f %.3f p %.2f dp %.3f alt %.2f T %.2f "
              "fields 0x%x\n",
              m.get("xacc"), m.get("yacc"), m.get("zacc"), m.get("xgyro"), m.get("ygyro"), m.get("zgyro"), m.get("xmag"),
              m.get("ymag"), m.get("zmag"), m.get("abs_pressure"), m.get("diff_pressure"), m.get("pressure_alt"),
              m.get("temperature"), static_cast<unsigned>(m.get("fields_updated")));
}

TEST(MavlinkCodec, ParserSurvivesNoiseSplitsAndCorruption) {
  std::vector<std::uint8_t> stream = {0x00, 0x13, 0xFD, 0x55};  // noise, including a false start marker
  const auto& hb = frame_of("HEARTBEAT");
  const auto& ac = frame_of("HIL_ACTUATOR_CONTROLS");
  stream.insert(stream.end(), hb.begin(), hb.end());
  std::vector<std::uint8_t> bad = ac;
  bad[20] ^= 0x40;  // corrupt one payload byte: CRC error
  stream.insert(stream.end(), bad.begin(), bad.end());
  stream.insert(stream.end(), ac.begin(), ac.end());
  Parser p;
  std::vector<ParsedFrame> got;
  for (std::size_t i = 0; i < stream.size(); i += 7) {  // fed in 7-byte pieces
    const std::size_t n = std::min<std::size_t>(7, stream.size() - i);
    for (auto& f : p.push(std::span<const std::uint8_t>(stream.data() + i, n))) got.push_back(std::move(f));
  }
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].message.def().name, "HEARTBEAT");
  EXPECT_EQ(got[1].message.def().name, "HIL_ACTUATOR_CONTROLS");
  EXPECT_FLOAT_EQ(static_cast<float>(got[1].message.get("controls", 0)), 0.5f);
  EXPECT_GE(p.stats().crc_errors, 1u);
}

TEST(MavlinkCodec, BadFieldAccessIsAnError) {
  Message m(hil_gps());
  EXPECT_THROW(m.set("no_such_field", 1.0), std::invalid_argument);
  EXPECT_THROW(m.set("satellites_visible", 300.0), std::out_of_range);
  EXPECT_THROW(m.set("lat", 1.0, 1), std::invalid_argument);  // not an array
  m.set("lat", -481234567.0);
  EXPECT_EQ(m.get("lat"), -481234567.0);  // int32, two's complement on the wire
}

TEST(MavlinkCodec, SequenceNumbersWrap) {
  SequenceCounter s;
  for (int i = 0; i < 255; ++i) s.next();
  EXPECT_EQ(s.next(), 255);
  EXPECT_EQ(s.next(), 0);
}

}  // namespace
}  // namespace evtol::mavlink
