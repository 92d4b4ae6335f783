// The simulator's side of a MAVLink HIL session (io_adapters/mavlink/hil_session.h):
// what goes out for a sample and in which order, which frame an answer belongs to
// (PX4's lockstep: the sample's time_usec comes back), and bad bytes on the wire counted
// without losing the good frames around them.

#include "io_adapters/mavlink/hil_session.h"

#include <random>

#include <gtest/gtest.h>

#include "io_adapters/mavlink/crc.h"
#include "io_adapters/mavlink/hil_messages.h"
#include "idl/contract/actuator_layout.h"
#include "sim_core/math/units.h"

namespace evtol::mavlink {
namespace {

// The paper aircraft's actuators (what the wire codecs take; the physics is not built).
const ActuatorLayout& paper() {
  static const ActuatorLayout a = load_actuator_layout(std::string(EVTOL_SOURCE_DIR) + "/config/aircraft/paper_evtol.yaml");
  return a;
}

ChannelMap map() { return load_channel_map(std::string(EVTOL_SOURCE_DIR) + "/config/mavlink/paper_evtol_channels.yaml"); }

SensorFrame sample(std::uint64_t frame, bool gnss) {
  SensorFrame s;
  s.frame = frame;
  s.time_ns = static_cast<std::int64_t>(frame) * 20000000;
  s.new_mask = kSensorImu | (gnss ? kSensorGnss : 0u);
  s.imu.specific_force_body_mps2 = Vec3(0.0, 0.0, -9.81);
  s.baro = {95460.0, 281.15, 520.3};
  s.gnss.fix_type = 3;
  return s;
}

std::vector<std::uint32_t> ids(std::span<const std::uint8_t> bytes) {
  Parser p;
  std::vector<std::uint32_t> out;
  for (const ParsedFrame& f : p.push(bytes)) out.push_back(f.header.message_id);
  return out;
}

std::vector<std::uint8_t> answer(std::uint64_t time_usec, double collective0_deg = 20.0) {
  AircraftControls u = paper().make_controls();
  for (double& c : u.rotor_collective_rad) c = deg_to_rad(10.0);
  u.rotor_collective_rad[0] = deg_to_rad(collective0_deg);
  return encode_v2(encode_actuator_controls(map(), u, true, time_usec), 7, 1, 1);
}

TEST(HilSession, ASampleGoesOutGpsFirstThenSensorStateAndOncePerSecondTimeAndHeartbeat) {
  HilSimSession session(map(), paper(), {2, 1.0, 1, 51});
  VehicleTruth truth;
  const std::uint32_t gps = hil_gps().id, sensor = hil_sensor().id, state = hil_state_quaternion().id,
                      time = system_time().id, beat = heartbeat().id;
  EXPECT_EQ(ids(session.encode_sample(sample(0, true), &truth)), (std::vector<std::uint32_t>{gps, sensor, state, time, beat}));
  EXPECT_EQ(ids(session.encode_sample(sample(1, false), &truth)), (std::vector<std::uint32_t>{sensor}));
  EXPECT_EQ(ids(session.encode_sample(sample(2, false), &truth)), (std::vector<std::uint32_t>{sensor, state}));
  EXPECT_EQ(ids(session.encode_sample(sample(3, false), nullptr)), (std::vector<std::uint32_t>{sensor}));
  for (std::uint64_t k = 4; k < 50; ++k) session.encode_sample(sample(k, false), nullptr);
  EXPECT_EQ(ids(session.encode_sample(sample(50, false), nullptr)), (std::vector<std::uint32_t>{sensor, time, beat}))
      << "1 s of sim time later";
  EXPECT_EQ(session.stats().samples_sent, 51u);
}

TEST(HilSession, AnAnswerBelongsToTheLatestSampleNotAfterItsTime) {
  HilSimSession session(map(), paper());
  for (std::uint64_t k = 0; k < 100; ++k) session.encode_sample(sample(k, false), nullptr);
  auto frames = [&](std::uint64_t t_usec) {
    const std::vector<HilAnswer> a = session.receive(answer(t_usec));
    return a.empty() ? -1 : static_cast<long>(a.front().frame);
  };
  EXPECT_EQ(frames(99 * 20000), 99);       // the sample's own time (PX4 lockstep)
  EXPECT_EQ(frames(98 * 20000 + 5000), 98);  // a controller clock slightly after sample 98
  EXPECT_EQ(frames(10 * 20000), -1) << "older than every remembered sample: stale";
  EXPECT_EQ(session.stats().stale_answers, 1u);
  const std::vector<HilAnswer> a = session.receive(answer(99 * 20000, 33.0));
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].sim_time_ns, 99 * 20000000LL);
  EXPECT_TRUE(a[0].command.armed);
  EXPECT_NEAR(a[0].command.controls.rotor_collective_rad[0], deg_to_rad(33.0), 1e-7);
  EXPECT_NEAR(a[0].command.controls.rotor_collective_rad[1], deg_to_rad(10.0), 1e-7);
}

TEST(HilSession, BadBytesAreCountedAndTheGoodFramesAroundThemStillArrive) {
  HilSimSession session(map(), paper());
  for (std::uint64_t k = 0; k < 10; ++k) session.encode_sample(sample(k, false), nullptr);
  std::vector<std::uint8_t> wire;
  auto add = [&](const std::vector<std::uint8_t>& b) { wire.insert(wire.end(), b.begin(), b.end()); };
  std::mt19937 rng(7);
  std::vector<std::uint8_t> noise(500);
  for (auto& b : noise) b = static_cast<std::uint8_t>(rng() & 0x7F);  // no 0xFD: pure noise
  add(noise);
  add(answer(1 * 20000));
  std::vector<std::uint8_t> bad_crc = answer(2 * 20000);
  bad_crc.back() ^= 0x55;
  add(bad_crc);
  std::vector<std::uint8_t> unknown = answer(3 * 20000);
  unknown[7] = 0xEE;  // message id 238 (not ours): its CRC_EXTRA is unknown
  add(unknown);
  std::vector<std::uint8_t> truncated = answer(4 * 20000);
  truncated.resize(truncated.size() / 2);
  add(truncated);
  add(answer(5 * 20000));
  std::vector<long> got;
  for (std::size_t i = 0; i < wire.size(); i += 37) {  // in bursts of odd sizes
    const std::size_t n = std::min<std::size_t>(37, wire.size() - i);
    for (const HilAnswer& a : session.receive({wire.data() + i, n})) got.push_back(static_cast<long>(a.frame));
  }
  for (const HilAnswer& a : session.receive(answer(6 * 20000))) got.push_back(static_cast<long>(a.frame));
  // The truncated frame swallows the start of the next one; the parser resynchronises.
  EXPECT_EQ(got.front(), 1);
  EXPECT_EQ(got.back(), 6);
  const ParserStats& p = session.parser_stats();
  EXPECT_GE(p.crc_errors, 1u);
  EXPECT_GE(p.unknown_messages, 1u);
  EXPECT_GE(p.skipped_bytes, noise.size());
  EXPECT_EQ(session.stats().answers, got.size());
}

// A frame whose CRC is right but whose payload is longer than its message allows, and a
// HIL_ACTUATOR_CONTROLS checked with another message's CRC_EXTRA (a peer on another
// dialect version): both counted, neither applied.
TEST(HilSession, OversizeFramesAndAWrongCrcExtraAreCounted) {
  HilSimSession session(map(), paper());
  session.encode_sample(sample(1, false), nullptr);
  auto framed = [](std::uint32_t id, const std::vector<std::uint8_t>& payload, std::uint8_t crc_extra) {
    std::vector<std::uint8_t> f;
    f.reserve(12 + payload.size());
    for (const std::uint32_t b : {0xFDu, static_cast<std::uint32_t>(payload.size()), 0u, 0u, 0u, 1u, 1u, id & 0xFFu,
                                  (id >> 8) & 0xFFu, (id >> 16) & 0xFFu}) {
      f.push_back(static_cast<std::uint8_t>(b));
    }
    for (const std::uint8_t b : payload) f.push_back(b);
    std::uint16_t crc = 0xFFFF;
    for (std::size_t i = 1; i < f.size(); ++i) crc_accumulate(f[i], crc);
    crc_accumulate(crc_extra, crc);
    f.push_back(static_cast<std::uint8_t>(crc & 0xFF));
    f.push_back(static_cast<std::uint8_t>(crc >> 8));
    return f;
  };
  // HEARTBEAT is 9 bytes long; 40 with a valid CRC is oversize.
  const std::vector<std::uint8_t> oversize = framed(heartbeat().id, std::vector<std::uint8_t>(40, 1), heartbeat().crc_extra);
  const std::vector<std::uint8_t> good = answer(20000);
  std::vector<std::uint8_t> payload;
  for (std::size_t i = 10; i + 2 < good.size(); ++i) payload.push_back(good[i]);
  const std::vector<std::uint8_t> wrong_extra =
      framed(hil_actuator_controls().id, payload, static_cast<std::uint8_t>(hil_actuator_controls().crc_extra + 1));
  std::vector<std::uint8_t> wire;
  for (const auto* part : {&oversize, &wrong_extra, &good}) {
    for (const std::uint8_t b : *part) wire.push_back(b);
  }
  const std::vector<HilAnswer> a = session.receive(wire);
  EXPECT_EQ(session.parser_stats().oversize_payloads, 1u);
  EXPECT_EQ(session.parser_stats().crc_errors, 1u);
  ASSERT_EQ(a.size(), 1u) << "only the good frame";
  EXPECT_EQ(a[0].frame, 1u);
}

TEST(HilSession, AMapForAnotherAircraftIsRefused) {
  ChannelMap m = map();
  m.surfaces = 2;
  EXPECT_THROW(HilSimSession(m, paper()), std::invalid_argument);
}

}  // namespace
}  // namespace evtol::mavlink
