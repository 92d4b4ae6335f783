// FGNetFDM v24 (io_adapters/flightgear/net_fdm.h) judged by how FlightGear 2020.3 reads it,
// not by our own convention: the packet is decoded here as FlightGear's code does it, from
//   src/Network/net_fdm.hxx   the struct FGNetFDM (FG_NET_FDM_VERSION 24): its fields in
//                             declaration order give the offsets (kFgNetFdm below);
//   src/Network/native_fdm.cxx FGNetFDM2Props(): network byte order (ntohl, htond) and the
//                             property each field becomes, with its conversion (fg_read below);
//   src/FDM/flightProperties.cxx the setters' units (rad -> deg, m -> ft);
//   src/Instrumentation/slip_skid_ball.cxx the ball's formula.
// (github.com/FlightGear/flightgear, branch release/2020.3, 85a9c13f.) The properties are
// then compared with the sim's state, with an attitude rotated on all three axes so that
// body and NED velocities differ.

#include "io_adapters/flightgear/net_fdm.h"

#include <bit>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "io_adapters/flightgear/origin_option.h"
#include "sim_core/math/frames.h"
#include "sim_core/math/units.h"

namespace evtol::flightgear {
namespace {

using Packet = std::array<std::uint8_t, kNetFdmSize>;

// FGNetFDM as declared in net_fdm.hxx (FG_MAX_ENGINES 4, FG_MAX_WHEELS 3, FG_MAX_TANKS 4).
struct FgField {
  const char* name;
  char type;  // 'u' uint32_t, 'i' int32_t, 'f' float, 'd' double
  int count;
};
constexpr FgField kFgNetFdm[] = {
    {"version", 'u', 1}, {"padding", 'u', 1},
    // Positions
    {"longitude", 'd', 1}, {"latitude", 'd', 1}, {"altitude", 'd', 1}, {"agl", 'f', 1}, {"phi", 'f', 1},
    {"theta", 'f', 1}, {"psi", 'f', 1}, {"alpha", 'f', 1}, {"beta", 'f', 1},
    // Velocities
    {"phidot", 'f', 1}, {"thetadot", 'f', 1}, {"psidot", 'f', 1}, {"vcas", 'f', 1}, {"climb_rate", 'f', 1},
    {"v_north", 'f', 1}, {"v_east", 'f', 1}, {"v_down", 'f', 1},
    {"v_body_u", 'f', 1}, {"v_body_v", 'f', 1}, {"v_body_w", 'f', 1},
    // Accelerations, stall
    {"A_X_pilot", 'f', 1}, {"A_Y_pilot", 'f', 1}, {"A_Z_pilot", 'f', 1}, {"stall_warning", 'f', 1},
    {"slip_deg", 'f', 1},
    // Engine status
    {"num_engines", 'u', 1}, {"eng_state", 'u', 4}, {"rpm", 'f', 4}, {"fuel_flow", 'f', 4}, {"fuel_px", 'f', 4},
    {"egt", 'f', 4}, {"cht", 'f', 4}, {"mp_osi", 'f', 4}, {"tit", 'f', 4}, {"oil_temp", 'f', 4}, {"oil_px", 'f', 4},
    // Consumables
    {"num_tanks", 'u', 1}, {"fuel_quantity", 'f', 4},
    // Gear status
    {"num_wheels", 'u', 1}, {"wow", 'u', 3}, {"gear_pos", 'f', 3}, {"gear_steer", 'f', 3},
    {"gear_compression", 'f', 3},
    // Environment
    {"cur_time", 'u', 1}, {"warp", 'i', 1}, {"visibility", 'f', 1},
    // Control surface positions (normalized values)
    {"elevator", 'f', 1}, {"elevator_trim_tab", 'f', 1}, {"left_flap", 'f', 1}, {"right_flap", 'f', 1},
    {"left_aileron", 'f', 1}, {"right_aileron", 'f', 1}, {"rudder", 'f', 1}, {"nose_wheel", 'f', 1},
    {"speedbrake", 'f', 1}, {"spoilers", 'f', 1},
};

// The struct's fields at their C offsets (each field aligned to its size, as on every ABI
// FlightGear builds for), read in network byte order: ntohl() for the 32-bit words, htond()
// (the two 32-bit halves swapped and each ntohl'd) for a double, htonf() for a float.
class FgNetFdm {
 public:
  explicit FgNetFdm(const Packet& b) : b_(b) {
    std::size_t at = 0, align = 1;
    for (const FgField& f : kFgNetFdm) {
      const std::size_t size = f.type == 'd' ? 8 : 4;
      at = (at + size - 1) / size * size;
      align = std::max(align, size);
      offset_[f.name] = at;
      at += size * static_cast<std::size_t>(f.count);
    }
    sizeof_ = (at + align - 1) / align * align;
  }
  std::size_t size() const { return sizeof_; }
  std::size_t offset(const std::string& name) const { return offset_.at(name); }
  std::uint32_t u(const std::string& name, std::size_t i = 0) const { return word(offset(name) + 4 * i); }
  std::int32_t i32(const std::string& name) const { return static_cast<std::int32_t>(u(name)); }
  double f(const std::string& name, std::size_t i = 0) const { return std::bit_cast<float>(u(name, i)); }
  double d(const std::string& name) const {
    const std::size_t at = offset(name);
    return std::bit_cast<double>(static_cast<std::uint64_t>(word(at)) << 32 | word(at + 4));
  }

 private:
  std::uint32_t word(std::size_t at) const {
    return static_cast<std::uint32_t>(b_[at]) << 24 | static_cast<std::uint32_t>(b_[at + 1]) << 16 |
           static_cast<std::uint32_t>(b_[at + 2]) << 8 | b_[at + 3];
  }
  const Packet& b_;
  std::map<std::string, std::size_t> offset_;
  std::size_t sizeof_ = 0;
};

constexpr double kSgRadToDeg = 180.0 / 3.14159265358979323846;  // SimGear SG_RADIANS_TO_DEGREES
constexpr double kSgMToFt = 3.28083989501312;                     // SimGear SG_METER_TO_FEET
constexpr double kFtToM = 0.3048;

// FGNetFDM2Props(net, net_byte_order = true) of native_fdm.cxx, line by line: the property
// tree FlightGear holds after the packet. Empty when FlightGear would drop the packet
// (FGNativeFDM::process() takes only sizeof(FGNetFDM) bytes) or reject it (version).
std::map<std::string, double> fg_read(const Packet& b) {
  const FgNetFdm n(b);
  std::map<std::string, double> p;
  if (b.size() != n.size() || n.u("version") != 24) return p;
  p["/position/latitude-deg"] = n.d("latitude") * kSgRadToDeg;  // set_Latitude(rad)
  p["/position/longitude-deg"] = n.d("longitude") * kSgRadToDeg;
  p["/position/altitude-ft"] = n.d("altitude") * kSgMToFt;  // set_Altitude(altitude * SG_METER_TO_FEET)
  if (n.f("agl") > -9000) p["/position/altitude-agl-ft"] = n.f("agl") * kSgMToFt;
  p["/orientation/roll-deg"] = n.f("phi") * kSgRadToDeg;
  p["/orientation/pitch-deg"] = n.f("theta") * kSgRadToDeg;
  p["/orientation/heading-deg"] = n.f("psi") * kSgRadToDeg;
  p["/orientation/alpha-deg"] = n.f("alpha") * kSgRadToDeg;
  p["/orientation/side-slip-rad"] = n.f("beta");
  p["/orientation/roll-rate-degps"] = n.f("phidot") * kSgRadToDeg;  // set_Euler_Rates
  p["/orientation/pitch-rate-degps"] = n.f("thetadot") * kSgRadToDeg;
  p["/orientation/yaw-rate-degps"] = n.f("psidot") * kSgRadToDeg;
  p["/velocities/airspeed-kt"] = n.f("vcas");  // set_V_calibrated_kts
  p["/velocities/vertical-speed-fps"] = n.f("climb_rate");
  p["/velocities/speed-north-fps"] = n.f("v_north");  // set_Velocities_Local
  p["/velocities/speed-east-fps"] = n.f("v_east");
  p["/velocities/speed-down-fps"] = n.f("v_down");
  p["/velocities/uBody-fps"] = n.f("v_body_u");  // set_Velocities_Body
  p["/velocities/vBody-fps"] = n.f("v_body_v");
  p["/velocities/wBody-fps"] = n.f("v_body_w");
  p["/accelerations/pilot/x-accel-fps_sec"] = n.f("A_X_pilot");  // set_Accels_Pilot_Body
  p["/accelerations/pilot/y-accel-fps_sec"] = n.f("A_Y_pilot");
  p["/accelerations/pilot/z-accel-fps_sec"] = n.f("A_Z_pilot");
  p["/sim/alarms/stall-warning"] = n.f("stall_warning");
  p["/instrumentation/slip-skid-ball/indicated-slip-skid"] = n.f("slip_deg");
  p["/instrumentation/slip-skid-ball/override"] = 1.0;
  p["num_engines"] = n.u("num_engines");
  for (std::size_t i = 0; i < n.u("num_engines") && i < 4; ++i) {
    const std::string e = "/engines/engine[" + std::to_string(i) + "]/";
    const std::uint32_t state = n.u("eng_state", i);
    if (state <= 2) {
      p[e + "cranking"] = state == 1;
      p[e + "running"] = state == 2;
    }
    p[e + "rpm"] = n.f("rpm", i);
    for (const char* k : {"fuel_flow", "fuel_px", "egt", "cht", "mp_osi", "tit", "oil_temp", "oil_px"})
      p[e + k] = n.f(k, i);
  }
  p["num_tanks"] = n.u("num_tanks");
  p["num_wheels"] = n.u("num_wheels");
  for (std::size_t i = 0; i < n.u("num_wheels") && i < 3; ++i) {
    const std::string g = "/gear/gear[" + std::to_string(i) + "]/";
    p[g + "wow"] = n.u("wow", i);
    p[g + "position-norm"] = n.f("gear_pos", i);
    p[g + "steering-norm"] = n.f("gear_steer", i);
    p[g + "compression-norm"] = n.f("gear_compression", i);
  }
  // cur_time, warp and visibility: read but not used ("these are ignored for now").
  p["/surface-positions/elevator-pos-norm"] = n.f("elevator");
  p["/surface-positions/flap-pos-norm"] = n.f("right_flap");  // written twice, left then right
  p["/surface-positions/rudder-pos-norm"] = n.f("rudder");
  return p;
}

// A state with every axis rotated and moving: roll 20, pitch 10, heading 240 deg.
VehicleTruth rotated_state() {
  VehicleTruth t;
  t.pos_ned_m = Vec3(120.0, -45.0, -30.0);
  t.geodetic = {48.1011, 11.5994, 550.0};
  t.euler = {deg_to_rad(20.0), deg_to_rad(10.0), deg_to_rad(-120.0)};
  t.q_ned_body = quat_from_euler(t.euler);
  t.vel_body_mps = Vec3(25.0, 3.0, -2.0);
  t.vel_ned_mps = t.q_ned_body * t.vel_body_mps;
  t.omega_body_radps = Vec3(0.10, -0.05, 0.20);
  t.specific_force_body_mps2 = Vec3(1.2, 0.8, -9.6);
  t.true_airspeed_mps = 25.3;
  t.angle_of_attack_rad = 0.04;
  t.sideslip_rad = -0.02;
  t.rotor_speed_radps = {100, 110, 0.5, 130, 140, 150};
  return t;
}

// 3-2-1 Euler angles of body q rotated by omega (body axes) for dt: q * exp(omega dt / 2).
EulerAngles euler_after(const VehicleTruth& t, double dt) {
  const Vec3 a = t.omega_body_radps * dt;
  return euler_from_quat(t.q_ned_body * Quat(Eigen::AngleAxisd(a.norm(), a.normalized())));
}

TEST(NetFdm, IsFlightGearsStructInSizeAndVersion) {
  const Packet b = encode_net_fdm(VehicleTruth{}, {});
  const FgNetFdm n(b);
  EXPECT_EQ(n.size(), 408u) << "sizeof(FGNetFDM): FGNativeFDM::process() reads only datagrams of this length";
  EXPECT_EQ(kNetFdmSize, n.size());
  EXPECT_EQ(n.offset("v_body_u"), 88u);
  EXPECT_EQ(n.offset("A_X_pilot"), 100u);
  EXPECT_EQ(n.offset("num_wheels"), 304u);
  EXPECT_EQ(n.offset("spoilers"), 404u);
  EXPECT_EQ(n.u("version"), 24u) << "FG_NET_FDM_VERSION";
  EXPECT_FALSE(fg_read(b).empty());
}

TEST(NetFdm, FlightGearReadsTheSimStateWithBodyVelocitiesInBodyAxes) {
  const VehicleTruth t = rotated_state();
  NetFdmExtras x;
  x.weight_on_wheels = true;
  x.agl_m = 30.0;
  auto p = fg_read(encode_net_fdm(t, x));
  ASSERT_FALSE(p.empty());
  EXPECT_NEAR(p["/position/latitude-deg"], 48.1011, 1e-9);
  EXPECT_NEAR(p["/position/longitude-deg"], 11.5994, 1e-9);
  EXPECT_NEAR(p["/position/altitude-ft"], 550.0 / kFtToM, 1e-6);
  EXPECT_NEAR(p["/position/altitude-agl-ft"], 30.0 / kFtToM, 1e-4);
  EXPECT_NEAR(p["/orientation/roll-deg"], 20.0, 1e-4);
  EXPECT_NEAR(p["/orientation/pitch-deg"], 10.0, 1e-4);
  EXPECT_NEAR(p["/orientation/heading-deg"], 240.0, 1e-4);
  EXPECT_NEAR(p["/orientation/alpha-deg"], rad_to_deg(0.04), 1e-5);
  EXPECT_NEAR(p["/orientation/side-slip-rad"], -0.02, 1e-7);

  // NED velocities in NED, body velocities in body axes: u, v, w rotated by FlightGear's
  // own roll, pitch and heading (3-2-1, NED <- body) give its north, east, down.
  const Vec3 ned_fps(p["/velocities/speed-north-fps"], p["/velocities/speed-east-fps"],
                     p["/velocities/speed-down-fps"]);
  const Vec3 body_fps(p["/velocities/uBody-fps"], p["/velocities/vBody-fps"], p["/velocities/wBody-fps"]);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(ned_fps[i] * kFtToM, t.vel_ned_mps[i], 1e-5) << i;
    EXPECT_NEAR(body_fps[i] * kFtToM, t.vel_body_mps[i], 1e-5) << i;
  }
  const double ph = deg_to_rad(p["/orientation/roll-deg"]), th = deg_to_rad(p["/orientation/pitch-deg"]),
               ps = deg_to_rad(p["/orientation/heading-deg"]);
  const Mat3 R_ned_body = (Eigen::AngleAxisd(ps, Vec3::UnitZ()) * Eigen::AngleAxisd(th, Vec3::UnitY()) *
                           Eigen::AngleAxisd(ph, Vec3::UnitX())).toRotationMatrix();
  EXPECT_LT((R_ned_body * body_fps - ned_fps).norm(), 1e-3) << "ft/s";
  EXPECT_GT((body_fps - ned_fps).norm(), 50.0) << "the attitude must tell body from NED apart";
  EXPECT_NEAR(p["/velocities/vertical-speed-fps"], -t.vel_ned_mps.z() / kFtToM, 1e-4);

  // Euler angle rates, by finite differences of the attitude the body rates turn.
  const double dt = 1e-5;
  const EulerAngles a = euler_after(t, -dt), b = euler_after(t, dt);
  EXPECT_NEAR(p["/orientation/roll-rate-degps"], rad_to_deg((b.roll_rad - a.roll_rad) / (2 * dt)), 1e-4);
  EXPECT_NEAR(p["/orientation/pitch-rate-degps"], rad_to_deg((b.pitch_rad - a.pitch_rad) / (2 * dt)), 1e-4);
  EXPECT_NEAR(p["/orientation/yaw-rate-degps"], rad_to_deg((b.yaw_rad - a.yaw_rad) / (2 * dt)), 1e-4);

  // Specific force in body axes, ft/s^2; the slip ball as FlightGear's own instrument draws it.
  EXPECT_NEAR(p["/accelerations/pilot/x-accel-fps_sec"] * kFtToM, 1.2, 1e-6);
  EXPECT_NEAR(p["/accelerations/pilot/y-accel-fps_sec"] * kFtToM, 0.8, 1e-6);
  EXPECT_NEAR(p["/accelerations/pilot/z-accel-fps_sec"] * kFtToM, -9.6, 1e-6);
  EXPECT_NEAR(p["/instrumentation/slip-skid-ball/indicated-slip-skid"],
              p["/accelerations/pilot/y-accel-fps_sec"] / -p["/accelerations/pilot/z-accel-fps_sec"] * 10.0, 1e-5);
  EXPECT_EQ(p["/sim/alarms/stall-warning"], 0.0);

  EXPECT_EQ(p["num_engines"], 4.0) << "FlightGear's arrays hold four engines";
  EXPECT_NEAR(p["/engines/engine[0]/rpm"], radps_to_rpm(100.0), 1e-3);
  EXPECT_NEAR(p["/engines/engine[3]/rpm"], radps_to_rpm(130.0), 1e-3);
  EXPECT_EQ(p["/engines/engine[0]/running"], 1.0);
  EXPECT_EQ(p["/engines/engine[2]/running"], 0.0) << "0.5 rad/s: stopped";
  EXPECT_EQ(p["/engines/engine[2]/cranking"], 0.0);
  EXPECT_EQ(p["/engines/engine[1]/fuel_flow"], 0.0);
  EXPECT_EQ(p["num_tanks"], 0.0);
  EXPECT_EQ(p["num_wheels"], 1.0);
  EXPECT_EQ(p["/gear/gear[0]/wow"], 1.0);
  EXPECT_EQ(p["/gear/gear[0]/position-norm"], 1.0) << "gear down";
  EXPECT_EQ(p["/surface-positions/elevator-pos-norm"], 0.0);
}

TEST(NetFdm, AirspeedIsCalibratedAirspeedOfTheStandardDay) {
  VehicleTruth t;
  t.true_airspeed_mps = 30.0;
  t.geodetic.altitude_msl_m = 0.0;
  EXPECT_NEAR(fg_read(encode_net_fdm(t, {}))["/velocities/airspeed-kt"], 30.0 * 3600.0 / 1852.0, 1e-4)
      << "CAS = TAS at sea level";
  // ISA at 3000 m (ICAO Doc 7488 table): density 0.90913 kg/m^3, ratio 0.74215; pressure
  // ratio 0.69192. At M 0.091 CAS exceeds EAS = TAS sqrt(sigma) by the first compressibility
  // term, (1 - p/p0) M^2 / 8 = 0.032 %.
  t.geodetic.altitude_msl_m = 3000.0;
  const double cas_kt = fg_read(encode_net_fdm(t, {}))["/velocities/airspeed-kt"];
  EXPECT_NEAR(cas_kt / (30.0 * std::sqrt(0.74215) * 3600.0 / 1852.0), 1.00032, 5e-5);
  // Drawn elsewhere, the air data stay the sim's.
  NetFdmExtras x;
  x.render_origin = GeodeticOrigin{37.6189, -122.375, 4.0};
  EXPECT_EQ(fg_read(encode_net_fdm(t, x))["/velocities/airspeed-kt"], cas_kt);
}

TEST(NetFdm, RenderOriginPlacesTheNedPositionAtThatPoint) {
  const VehicleTruth t = rotated_state();
  NetFdmExtras x;
  x.render_origin = GeodeticOrigin{37.6189, -122.375, 4.0};
  auto p = fg_read(encode_net_fdm(t, x));
  // 120 m north, 45 m west, 30 m up of the point: on a sphere of the local radius of
  // curvature (~6.37e6 m) that is the haversine distance sqrt(120^2 + 45^2) = 128.2 m.
  const double lat0 = deg_to_rad(37.6189), lat = deg_to_rad(p["/position/latitude-deg"]);
  const double dlat = lat - lat0, dlon = deg_to_rad(p["/position/longitude-deg"] + 122.375);
  const double h = std::pow(std::sin(dlat / 2), 2) + std::cos(lat0) * std::cos(lat) * std::pow(std::sin(dlon / 2), 2);
  EXPECT_NEAR(2.0 * 6.37e6 * std::asin(std::sqrt(h)), std::hypot(120.0, 45.0), 0.5);
  EXPECT_GT(dlat, 0.0) << "north";
  EXPECT_LT(dlon, 0.0) << "west";
  EXPECT_NEAR(p["/position/altitude-ft"] * kFtToM, 34.0, 1e-6) << "4 m + 30 m up";
  EXPECT_NEAR(p["/orientation/heading-deg"], 240.0, 1e-4) << "only the position moves";
}

TEST(OriginOption, ParsesLatLonAlt) {
  const GeodeticOrigin o = parse_origin("37.6189,-122.3750,4");
  EXPECT_DOUBLE_EQ(o.latitude_deg, 37.6189);
  EXPECT_DOUBLE_EQ(o.longitude_deg, -122.375);
  EXPECT_DOUBLE_EQ(o.altitude_msl_m, 4.0);
  EXPECT_DOUBLE_EQ(parse_origin("-33.9,151.2,-2.5e1").altitude_msl_m, -25.0);
}

TEST(OriginOption, RejectsWhatIsNotThreeNumbersInRange) {
  const auto message = [](const char* text) {
    try {
      parse_origin(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  for (const char* bad : {"", "48.1,11.6", "48.1,11.6,520,1", "a,b,c", "48.1,,520", "48.1, 11.6, 520", "nan,0,0",
                          "48.1;11.6;520", "48.1,11.6,520m"})
    EXPECT_NE(message(bad).find("expected LAT_DEG,LON_DEG,ALT_M"), std::string::npos) << bad << ": " << message(bad);
  EXPECT_NE(message("91,0,0").find("latitude 91 is outside -89..89 deg"), std::string::npos) << message("91,0,0");
  EXPECT_NE(message("0,-181,0").find("longitude -181 is outside"), std::string::npos);
  EXPECT_NE(message("0,0,12000").find("altitude 12000 is outside -500..9000 m"), std::string::npos);
}

}  // namespace
}  // namespace evtol::flightgear
