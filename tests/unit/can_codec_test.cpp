// SLCAN lines (io_adapters/can/slcan.h) against the Linux kernel's slcan examples
// (../shared/specs/slcan_notes.md), DBC files (io_adapters/can/dbc.h): the format's bit
// numbering for Intel and Motorola signals, scaling, and errors naming file and line;
// the HIL layout of config/can/paper_evtol.dbc round trip (io_adapters/can/can_hil.h).

#include <gtest/gtest.h>

#include "io_adapters/can/can_hil.h"
#include "io_adapters/can/dbc.h"
#include "io_adapters/can/slcan.h"
#include "idl/contract/actuator_layout.h"
#include "sim_core/math/units.h"
#include "support/paper_actuators.h"

namespace evtol::can {
namespace {

std::vector<SlcanItem> parse(const std::string& s) {
  SlcanParser p;
  return p.push({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()});
}

CanFrame frame(std::uint32_t id, bool ext, std::vector<std::uint8_t> data, bool remote = false) {
  CanFrame f;
  f.id = id;
  f.extended = ext;
  f.remote = remote;
  f.len = static_cast<std::uint8_t>(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) f.data[i] = data[i];
  return f;
}

TEST(Slcan, TheKernelExamplesEncodeAndParse) {
  EXPECT_EQ(slcan_encode(frame(0x123, false, {})), "t1230\r");
  EXPECT_EQ(slcan_encode(frame(0x456, false, {0x11, 0x22, 0x33})), "t4563112233\r");
  EXPECT_EQ(slcan_encode(frame(0x12ABCDEF, true, {0xAA, 0x55})), "T12ABCDEF2AA55\r");
  CanFrame r = frame(0x123, false, {});
  r.remote = true;
  r.len = 0;
  EXPECT_EQ(slcan_encode(r), "r1230\r");
  const auto items = parse("t4563112233\rT12abcdef2aa55\rr1230\rt1230\r");  // lower-case hex accepted
  ASSERT_EQ(items.size(), 4u);
  EXPECT_EQ(std::get<CanFrame>(items[0]), frame(0x456, false, {0x11, 0x22, 0x33}));
  EXPECT_EQ(std::get<CanFrame>(items[1]), frame(0x12ABCDEF, true, {0xAA, 0x55}));
  EXPECT_TRUE(std::get<CanFrame>(items[2]).remote);
  // The longest classic line, with a timestamp: "T1111222281122334455667788EA5F".
  const auto ts = parse("T1111222281122334455667788EA5F\r");
  ASSERT_EQ(ts.size(), 1u);
  EXPECT_EQ(std::get<CanFrame>(ts[0]), frame(0x11112222, true, {0x11, 0x22, 0x33, 0x44, 0x55, 0x66, 0x77, 0x88}));
}

TEST(Slcan, FdFramesUseTheDlcCodes) {
  CanFrame f = frame(0x10, false, std::vector<std::uint8_t>(12, 0xA5));
  f.fd = true;
  f.bitrate_switch = true;
  const std::string line = slcan_encode(f);
  EXPECT_EQ(line.substr(0, 5), "b0109");  // DLC 9 = 12 bytes
  const auto back = parse(line);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(std::get<CanFrame>(back[0]), f);
  f.len = 10;  // no DLC code
  EXPECT_THROW(slcan_encode(f), std::invalid_argument);
}

TEST(Slcan, BadLinesAreCountedAndParsingGoesOn) {
  SlcanParser p;
  const std::string junk = "t12G1AA\r"        // bad hex in the id
                           "t8001AA\r"        // 11-bit id above 7FF
                           "t1232AA\r"        // says 2 bytes, carries 1
                           "t1239" "00\r"     // DLC 9 on a classic frame
                           "q\r"              // no such command
                           + std::string(300, 'A') + "\r"  // longer than any frame
                           + "\x07"           // BEL: an error reply
                           + "z\r\r"          // transmit ack, OK reply
                           + "S6\rO\r"        // commands
                           + "t4563112233\r";
  const auto items = p.push({reinterpret_cast<const std::uint8_t*>(junk.data()), junk.size()});
  EXPECT_EQ(p.stats().bad_lines, 5u);
  EXPECT_EQ(p.stats().overlong_lines, 1u);
  EXPECT_EQ(p.stats().errors_received, 1u);
  EXPECT_EQ(p.stats().commands, 2u);
  EXPECT_EQ(p.stats().frames, 1u);
  EXPECT_EQ(std::get<CanFrame>(items.back()), frame(0x456, false, {0x11, 0x22, 0x33}));
  EXPECT_EQ(slcan_bitrate_command(500000), "S6");
  EXPECT_THROW(slcan_bitrate_command(333333), std::invalid_argument);
}

const char* kDbc = R"(VERSION ""
NS_ :
	CM_
BS_:
BU_: A B
BO_ 100 Intel: 8 A
 SG_ u16 : 0|16@1+ (0.5,10) [0|0] "x" B
 SG_ s12 : 16|12@1- (1,0) [0|0] "" B
 SG_ flag : 63|1@1+ (1,0) [0|1] "" B
BO_ 2147484159 Moto: 8 B
 SG_ word : 7|16@0+ (1,0) [0|0] "" A
 SG_ nib : 19|4@0- (1,0) [0|0] "" A
CM_ BO_ 100 "a comment
over two lines; with a semicolon inside quotes";
BA_ "GenMsgCycleTime" BO_ 100 20;
VAL_ 100 flag 0 "off" 1 "on" ;
)";

TEST(Dbc, IntelAndMotorolaBitsScalingAndCycleTimes) {
  const Dbc db = parse_dbc(kDbc, "t.dbc");
  ASSERT_EQ(db.messages.size(), 2u);
  const DbcMessage& in = db.messages[0];
  EXPECT_EQ(in.cycle_time_ms, 20);
  EXPECT_EQ(db.nodes, (std::vector<std::string>{"A", "B"}));
  std::vector<std::uint8_t> d(8, 0);
  EXPECT_TRUE(in.signal("u16")->encode(10.0 + 0.5 * 0x1234, d));
  EXPECT_TRUE(in.signal("s12")->encode(-2.0, d));
  EXPECT_TRUE(in.signal("flag")->encode(1.0, d));
  // Intel: least significant byte first; -2 in 12 bits is 0xFFE from bit 16 on.
  EXPECT_EQ(d, (std::vector<std::uint8_t>{0x34, 0x12, 0xFE, 0x0F, 0, 0, 0, 0x80}));
  EXPECT_EQ(in.signal("s12")->decode(d), -2.0);
  EXPECT_EQ(in.signal("u16")->decode(d), 10.0 + 0.5 * 0x1234);
  EXPECT_FALSE(in.signal("s12")->encode(5000.0, d)) << "beyond 12 signed bits: saturated";
  EXPECT_EQ(in.signal("s12")->decode(d), 2047.0);
  // Extended id: bit 31 set in the file.
  const DbcMessage* m = db.message(0x1FF, true);
  ASSERT_NE(m, nullptr);
  std::vector<std::uint8_t> e(8, 0);
  // Motorola: the start bit is the MSB (byte 0 bit 7 for "word"): big-endian bytes 0-1;
  // "nib" from byte 2 bit 3 down to bit 0.
  m->signal("word")->encode(0x1234, e);
  m->signal("nib")->encode(-3.0, e);
  EXPECT_EQ(e, (std::vector<std::uint8_t>{0x12, 0x34, 0x0D, 0, 0, 0, 0, 0}));
  EXPECT_EQ(m->signal("nib")->decode(e), -3.0);
  EXPECT_EQ(m->signal("word")->decode(e), 0x1234);
}

std::string dbc_error(const std::string& text) {
  try {
    parse_dbc(text, "bad.dbc");
  } catch (const DbcError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Dbc, ErrorsNameTheFileAndLine) {
  const std::string head = "VERSION \"\"\nBU_: A B\nBO_ 100 M: 2 A\n";
  EXPECT_NE(dbc_error(head + " SG_ x : 8|16@1+ (1,0) [0|0] \"\" B\n").find("bad.dbc:4: signal x reaches bit 16, outside"),
            std::string::npos);
  EXPECT_NE(dbc_error(head + " SG_ x : 0|8@1+ (1,0) [0|0] \"\" B\n SG_ y : 4|8@1+ (1,0) [0|0] \"\" B\n")
                .find("bad.dbc:5: signal y overlaps"),
            std::string::npos);
  EXPECT_NE(dbc_error(head + " SG_ x : 0|8@1+ (1 0) [0|0] \"\" B\n").find("bad.dbc:4: expected SG_"), std::string::npos);
  EXPECT_NE(dbc_error(head + " SG_ x M : 0|8@1+ (1,0) [0|0] \"\" B\n").find("multiplexed signals are not supported"),
            std::string::npos);
  EXPECT_NE(dbc_error(head + "BO_ 100 N: 2 A\n").find("bad.dbc:4: id 100 defined twice"), std::string::npos);
  EXPECT_NE(dbc_error(head + "BO_ 3000 N: 2 A\n").find("neither an 11-bit id"), std::string::npos);
  EXPECT_NE(dbc_error(head + "BO_ 101 N: 9 A\n").find("not a CAN or CAN FD length"), std::string::npos);
  EXPECT_NE(dbc_error(head + "FOO_ bar;\n").find("bad.dbc:4: unknown statement 'FOO_'"), std::string::npos);
  EXPECT_NE(dbc_error(head + "SIG_VALTYPE_ 100 x : 1;\n").find("float signals"), std::string::npos);
  EXPECT_NE(dbc_error(head + "BA_ \"GenMsgCycleTime\" BO_ 7 20;\n").find("which no BO_ defines"), std::string::npos);
  EXPECT_NE(dbc_error(head + "CM_ \"never closed\n").find("not closed with ';'"), std::string::npos);
  EXPECT_NE(dbc_error(" SG_ x : 0|8@1+ (1,0) [0|0] \"\" B\n").find("bad.dbc:1: SG_ outside a BO_"), std::string::npos);
  EXPECT_THROW(load_dbc("/nonexistent.dbc"), DbcError);
  // Numbers too large for their field (found by tests/fuzz/dbc_parser_fuzz).
  EXPECT_NE(dbc_error(head + " SG_ x : 99999999999|8@1+ (1,0) [0|0] \"\" B\n").find("bad.dbc:4: start bit 99999999999 is too large"),
            std::string::npos);
  EXPECT_NE(dbc_error("BO_ 999999999999999999999 M: 2 A\n").find("bad.dbc:1: id 999999999999999999999 is too large"),
            std::string::npos);
}

TEST(CanHil, ThePaperLayoutCarriesASampleAndACommandBothWays) {
  const CanHilLayout layout(load_dbc(std::string(EVTOL_SOURCE_DIR) + "/config/can/paper_evtol.dbc"), 6, 4);
  CanSimSession sim(layout, test::paper_actuators());
  CanFcSession fc(layout);
  SensorFrame s;
  s.frame = 5;
  s.time_ns = 100000000;  // 100 ms: the 100 ms GNSS frames are due
  s.imu.specific_force_body_mps2 = Vec3(0.5, -0.25, -9.81);
  s.imu.angular_rate_body_radps = Vec3(0.01, -0.02, 0.3);
  s.magnetic_field_body_gauss = Vec3(0.21, 0.015, 0.436);
  s.baro = {95232.0, 284.77, 520.25};
  s.air.differential_pressure_pa = 1850.0;
  s.gnss.fix_type = 3;
  s.gnss.satellites = 12;
  s.gnss.fix_time_ns = 0;
  s.gnss.position = {48.1000123, 11.6000456, 620.5};
  s.gnss.vel_ned_mps = Vec3(55.12, -3.4, 0.25);
  std::optional<SensorFrame> got;
  const std::vector<CanFrame> frames = sim.encode_sample(s);
  EXPECT_EQ(frames.back().id, 256u) << "the sync frame last";
  EXPECT_EQ(frames.size(), 10u);  // IMU x2, mag, baro, air data, 4 GNSS, sync
  for (const CanFrame& f : frames) {
    if (auto r = fc.receive(f)) got = r;
  }
  ASSERT_TRUE(got);
  EXPECT_EQ(got->time_ns, s.time_ns);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(got->imu.specific_force_body_mps2[i], s.imu.specific_force_body_mps2[i], 0.0025);
    EXPECT_NEAR(got->imu.angular_rate_body_radps[i], s.imu.angular_rate_body_radps[i], 0.0001);
    EXPECT_NEAR(got->magnetic_field_body_gauss[i], s.magnetic_field_body_gauss[i], 1e-5);
    EXPECT_NEAR(got->gnss.vel_ned_mps[i], s.gnss.vel_ned_mps[i], 0.005);
  }
  EXPECT_NEAR(got->baro.pressure_altitude_m, 520.25, 0.0005);
  EXPECT_NEAR(got->air.true_airspeed_mps, 55.6, 1.0);  // 1850 Pa at 95232 Pa, 284.77 K
  EXPECT_NEAR(got->gnss.position.latitude_deg, 48.1000123, 1e-7);
  EXPECT_NE(got->new_mask & kSensorGnss, 0u);
  EXPECT_EQ(sim.encode_sample([&] { SensorFrame t = s; t.time_ns += 20000000; return t; }()).size(), 6u)
      << "20 ms later: no GNSS frames";
  // The answer for the first sample.
  AircraftControls u = test::paper_actuators().make_controls();
  for (std::size_t i = 0; i < 6; ++i) {
    u.rotor_speed_radps[i] = 100.0;
    u.rotor_collective_rad[i] = deg_to_rad(30.0 + static_cast<double>(i));
    u.tilt_cmd_rad[i] = deg_to_rad(88.0 + static_cast<double>(i));
  }
  u.deflection_rad = {deg_to_rad(-2.0), deg_to_rad(2.0), deg_to_rad(5.5), deg_to_rad(-5.5)};
  const std::vector<CanFrame> cmd = fc.encode_command(u, true, 100000);
  EXPECT_EQ(cmd.back().id, 560u) << "the status frame last";
  std::vector<CanFrame> without_status(cmd.begin(), cmd.end() - 1);
  EXPECT_TRUE(sim.receive(without_status).empty()) << "no answer before the status frame";
  const std::vector<CanAnswer> a = sim.receive({cmd.back()});
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].frame, 5u);
  EXPECT_TRUE(a[0].armed);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(a[0].controls.rotor_collective_rad[i], u.rotor_collective_rad[i], deg_to_rad(0.001));
    EXPECT_NEAR(a[0].controls.tilt_cmd_rad[i], u.tilt_cmd_rad[i], deg_to_rad(0.0025));
    EXPECT_EQ(a[0].controls.rotor_speed_radps[i], 100.0);
  }
  for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(a[0].controls.deflection_rad[k], u.deflection_rad[k], deg_to_rad(0.0005));
  // Frames that are not ours are counted, not applied.
  CanFrame stray = cmd.back();
  stray.id = 0x7AB;
  CanFrame shortened = cmd.back();
  shortened.len = 4;
  EXPECT_TRUE(sim.receive({stray, shortened}).empty());
  EXPECT_EQ(sim.stats().unknown_ids, 1u);
  EXPECT_EQ(sim.stats().wrong_lengths, 1u);
}

TEST(CanHil, ALayoutThatMissesAnActuatorOrNamesAnUnknownQuantityIsRefused) {
  const std::string dbc = std::string(EVTOL_SOURCE_DIR) + "/config/can/paper_evtol.dbc";
  try {
    CanHilLayout(load_dbc(dbc), 8, 4);
    ADD_FAILURE() << "8 rotors accepted";
  } catch (const DbcError& e) {
    EXPECT_NE(std::string(e.what()).find("no signal collective_deg_6"), std::string::npos) << e.what();
  }
  Dbc d = load_dbc(dbc);
  d.messages[1].signals[0].name = "specific_force_q_mps2";
  try {
    CanHilLayout(d, 6, 4);
    ADD_FAILURE() << "unknown quantity accepted";
  } catch (const DbcError& e) {
    EXPECT_NE(std::string(e.what()).find("paper_evtol.dbc:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("specific_force_q_mps2 of ImuAccel"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace evtol::can
