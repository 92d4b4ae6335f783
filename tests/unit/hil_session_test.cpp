// The simulator's side of a MAVLink HIL session (io_adapters/mavlink/hil_session.h):
// what goes out for a sample and in which order, which frame an answer belongs to
// (PX4's lockstep: the sample's time_usec comes back), and bad bytes on the wire counted
// without losing the good frames around them.

#include "io_adapters/mavlink/hil_session.h"

#include <random>

#include <gtest/gtest.h>

#include "io_adapters/mavlink/crc.h"
#include "io_adapters/mavlink/hil_messages.h"
#include "common/utc_time.h"
#include "idl/contract/actuator_layout.h"
#include "sim_core/math/units.h"
#include "support/paper_actuators.h"

namespace evtol::mavlink {
namespace {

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
  AircraftControls u = test::paper_actuators().make_controls();
  for (double& c : u.rotor_collective_rad) c = deg_to_rad(10.0);
  u.rotor_collective_rad[0] = deg_to_rad(collective0_deg);
  return encode_v2(encode_actuator_controls(map(), u, true, time_usec), 7, 1, 1);
}

TEST(HilSession, ASampleGoesOutGpsFirstThenSensorStateAndOncePerSecondTimeAndHeartbeat) {
  HilSimSession session(map(), test::paper_actuators(), {2, 1.0, 1, 51});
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
  HilSimSession session(map(), test::paper_actuators());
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
  HilSimSession session(map(), test::paper_actuators());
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
  HilSimSession session(map(), test::paper_actuators());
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
  EXPECT_THROW(HilSimSession(m, test::paper_actuators()), std::invalid_argument);
}

// PX4's conventions (hil_session.h, "px4"; docs/px4.md).
std::vector<ParsedFrame> frames(std::span<const std::uint8_t> bytes) {
  Parser p;
  return p.push(bytes);
}

std::vector<std::uint8_t> px4_answer(std::uint64_t time_usec, std::uint64_t flags) {
  Message m(hil_actuator_controls());
  m.set_u64("time_usec", time_usec);
  m.set("mode", 129);
  m.set_u64("flags", flags);
  return encode_v2(m, 3, 1, 1);
}

TEST(HilSession, Px4StampsAreNeverZeroItsTimesAreUtcAndAResendHasFreshSequenceNumbers) {
  HilSessionConfig c{1, 1.0, 1, 51};
  c.profile = HilProfile::kPx4;
  const std::int64_t utc = parse_utc_usec("2026-06-21T10:00:00Z");  // the scenario's start_utc
  EXPECT_EQ(utc, 1782036000LL * 1000000);
  HilSimSession session(map(), test::paper_actuators(), c);
  VehicleTruth truth;
  SensorFrame s0 = sample(0, true);
  s0.utc_start_usec = utc;
  const auto first = frames(session.encode_sample(s0, &truth));
  ASSERT_EQ(first.size(), 5u);
  EXPECT_EQ(first[0].message.get_u64("time_usec"), static_cast<std::uint64_t>(utc)) << "HIL_GPS in UTC";
  EXPECT_EQ(first[1].message.get_u64("time_usec"), 1u) << "HIL_SENSOR at sim time 0 goes out as 1 us";
  EXPECT_EQ(first[3].message.get_u64("time_unix_usec"), static_cast<std::uint64_t>(utc));
  const auto again = frames(session.encode_sample(s0, &truth));
  EXPECT_EQ(again[0].header.sequence, static_cast<std::uint8_t>(first.back().header.sequence + 1));
  EXPECT_EQ(session.stats().samples_sent, 1u) << "a resend is the same sample";
  EXPECT_THROW(parse_utc_usec("2026-02-30T00:00:00Z"), std::invalid_argument);
  EXPECT_THROW(parse_utc_usec("2026-06-21 10:00:00"), std::invalid_argument);
}

TEST(HilSession, Px4LockstepAnswersMatchByStampABoardsClockByArrival) {
  HilSessionConfig c{1, 1.0, 1, 51};
  c.profile = HilProfile::kPx4;
  HilSimSession sitl(map(), test::paper_actuators(), c), hitl(map(), test::paper_actuators(), c);
  for (std::uint64_t k = 0; k < 5; ++k) {
    sitl.encode_sample(sample(k, false), nullptr);
    hitl.encode_sample(sample(k, false), nullptr);
  }
  // SITL in lockstep: the stamp of sample 2 (40 ms + 1 us), flags 1, then 3 and 4.
  auto a = sitl.receive(px4_answer(40001, 1));
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].frame, 2u);
  EXPECT_EQ(sitl.receive(px4_answer(60001, 1)).at(0).frame, 3u);
  EXPECT_EQ(sitl.receive(px4_answer(80001, 1)).at(0).frame, 4u);
  // Once a peer has echoed stamps three times in a row, an answer that matches no sample is
  // stale, not the newest's.
  EXPECT_TRUE(sitl.receive(px4_answer(40000, 1)).empty());
  EXPECT_EQ(sitl.stats().stale_answers, 1u);
  // A HITL board: its own clock (7 s since boot), flags its motor bitmask: the newest sample.
  a = hitl.receive(px4_answer(7000000, 0b1111));
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].frame, 4u);
  a = hitl.receive(px4_answer(10, 0b1111));  // a board clock behind sim time: the same
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].frame, 4u);
  EXPECT_EQ(hitl.stats().answers_by_arrival, 2u);
  // The board's clock meets a sample's stamp by chance (sample 1's, 20 ms + 1 us): that
  // answer is sample 1's, but the board is still no lockstep peer; its next answer, on its
  // own clock again, answers the newest sample, not nothing.
  a = hitl.receive(px4_answer(20001, 0b1111));
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].frame, 1u);
  a = hitl.receive(px4_answer(7004000, 0b1111));
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].frame, 4u);
  EXPECT_EQ(hitl.stats().stale_answers, 0u);
}

TEST(HilSession, SetMessageIntervalIsAcknowledgedAndHonouredAndAutoFollowsAPx4Heartbeat) {
  HilSessionConfig c{1, 1.0, 1, 51};
  c.profile = HilProfile::kAuto;
  HilSimSession session(map(), test::paper_actuators(), c);
  EXPECT_EQ(session.profile(), HilProfile::kGeneric);
  VehicleTruth truth;
  session.encode_sample(sample(0, false), &truth);
  session.encode_sample(sample(1, false), &truth);  // 20 ms frames
  Message hb(heartbeat());
  hb.set("autopilot", 12);  // MAV_AUTOPILOT_PX4, as PX4 sends it on connecting
  Message cmd(command_long());
  cmd.set("command", 511);
  cmd.set("param1", 115);   // HIL_STATE_QUATERNION
  cmd.set("param2", 60000);  // every 60 ms: every third 20 ms frame
  Message other(command_long());
  other.set("command", 511);
  other.set("param1", 107);  // HIL_SENSOR: the sim's rate, denied
  std::vector<std::uint8_t> in = encode_v2(hb, 0, 1, 1);
  for (const Message* m : {&cmd, &other}) {
    const auto b = encode_v2(*m, 1, 1, 1);
    in.insert(in.end(), b.begin(), b.end());
  }
  EXPECT_TRUE(session.receive(in).empty());
  EXPECT_EQ(session.profile(), HilProfile::kPx4);
  EXPECT_EQ(session.state_every_frames(), 3);
  HilSimSession later(map(), test::paper_actuators(), c);
  later.receive(encode_v2(hb, 0, 1, 1));
  later.peer_lost();  // the link went; the next peer is taken as it says it is
  EXPECT_EQ(later.profile(), HilProfile::kGeneric);
  const auto acks = frames(session.take_replies());
  ASSERT_EQ(acks.size(), 2u);
  EXPECT_EQ(acks[0].header.message_id, command_ack().id);
  EXPECT_EQ(acks[0].message.get("command"), 511.0);
  EXPECT_EQ(acks[0].message.get("result"), 0.0);  // MAV_RESULT_ACCEPTED
  EXPECT_EQ(acks[1].message.get("result"), 2.0);  // MAV_RESULT_DENIED
  EXPECT_EQ(acks[0].message.get("target_system"), 1.0) << "addressed to the sender";
  EXPECT_TRUE(session.take_replies().empty());
  // The operator's --state-every 0 (a board's own estimator) is not the peer's to undo, and a
  // command for another system is not ours to answer.
  HilSimSession off(map(), test::paper_actuators(), {0, 1.0, 1, 51});
  Message other_system(command_long());
  other_system.set("target_system", 9);
  other_system.set("command", 511);
  std::vector<std::uint8_t> in2 = encode_v2(cmd, 2, 1, 1);
  const auto b2 = encode_v2(other_system, 3, 1, 1);
  in2.insert(in2.end(), b2.begin(), b2.end());
  off.receive(in2);
  EXPECT_EQ(off.state_every_frames(), 0);
  const auto acks2 = frames(off.take_replies());
  ASSERT_EQ(acks2.size(), 1u);
  EXPECT_EQ(acks2[0].message.get("result"), 2.0);
}

}  // namespace
}  // namespace evtol::mavlink
