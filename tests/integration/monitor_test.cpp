// evtol_monitor as a process beside two realtime sims on one domain: vehicle 1 climbing on the
// echo controller, vehicle 2 holding with no controller. Foxglove's own protocol client
// (@foxglove/ws-protocol over `ws`, tests/peers) gets the four channels with both vehicles'
// messages (both fly the paper aircraft, which has a powertrain: both publish
// /evtol/powertrain), each vehicle within its own rate budget and vehicle 1's values the sim's;
// headless Chromium (Debian's chromium + chromium-driver through python3-selenium) shows the
// page live, both vehicles in its table and vehicle 1 in its cards (its powertrain among them),
// checked by what it says and by a screenshot, and vehicle 2's once chosen; and bad requests
// get clear answers.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>
#include <thread>

#include <gtest/gtest.h>

#include "support/data_file.h"
#include "support/peer_output.h"
#include "support/process.h"
#include "support/state_log_csv.h"
#include "support/test_domain.h"

namespace evtol {
namespace {

namespace fs = std::filesystem;

struct Dir {
  fs::path p = fs::temp_directory_path() / ("evtol_mon_" + std::to_string(getpid()));
  Dir() { fs::create_directories(p); }
  ~Dir() { fs::remove_all(p); }
  std::string operator/(const std::string& f) const { return (p / f).string(); }
};

// paper_ground.yaml as vehicle 2's scenario, written into `d`: its vehicle_id, and its
// relative paths ("../aircraft/...") made absolute so that it loads from there.
std::string vehicle2_scenario(const Dir& d) {
  std::string s = test::read_text_file(test::source_path("config/scenarios/paper_ground.yaml"));
  const std::size_t id = s.find("vehicle_id: 1");
  if (id == std::string::npos) {
    ADD_FAILURE() << "paper_ground.yaml no longer says vehicle_id: 1";
  } else {
    s.replace(id, 13, "vehicle_id: 2");
  }
  const std::string config = test::source_path("config") + "/";
  for (std::size_t at = s.find("../"); at != std::string::npos; at = s.find("../", at + config.size())) {
    s.replace(at, 3, config);
  }
  const std::string file = d / "vehicle2.yaml";
  std::ofstream(file) << s;
  return file;
}

// Two realtime sims on one domain: vehicle 1 with the echo controller climbing to 10 m, vehicle 2
// with no controller (it holds); the monitor on test_port(0), showing every vehicle.
struct LiveRun {
  const Dir& d;
  std::string domain = std::to_string(test::test_domain()), port = std::to_string(test::test_port(0));
  test::Process sim, sim2, monitor, controller;
  explicit LiveRun(const Dir& dir)
      : d(dir),
        sim({EVTOL_SIM_EXE, "--scenario", test::source_path("config/scenarios/paper_ground.yaml"), "--mode", "realtime",
             "--domain", domain, "--state-log", d / "state.csv"},
            d / "sim.log"),
        sim2({EVTOL_SIM_EXE, "--scenario", vehicle2_scenario(d), "--mode", "realtime", "--domain", domain},
             d / "sim2.log"),
        monitor({EVTOL_MONITOR_EXE, "--port", port, "--domain", domain}, d / "monitor.log"),
        controller({EVTOL_ECHO_EXE, "--aircraft", test::source_path("config/aircraft/paper_evtol.yaml"), "--domain",
                    domain, "--climb-to", "10", "--collective-deg", "8"},
                   d / "echo.log") {
    for (int i = 0; i < 100 && monitor.log().find("ws://") == std::string::npos; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  ~LiveRun() {
    controller.signal(SIGTERM);
    controller.wait(10.0);
    monitor.signal(SIGTERM);
    EXPECT_EQ(monitor.wait(10.0), 0) << monitor.log();
    sim.signal(SIGTERM);
    sim2.signal(SIGTERM);
    EXPECT_EQ(sim.wait(30.0), 0) << sim.log();
    EXPECT_EQ(sim2.wait(30.0), 0) << sim2.log();
  }
};

// The text of the first "key": "..." in `json` (empty, and a failure, if there is none).
std::string peer_text(const std::string& json, const std::string& key) {
  const std::string k = "\"" + key + "\": \"";
  const std::size_t at = json.find(k);
  if (at == std::string::npos) {
    ADD_FAILURE() << "no text " << key << " in the peer's output";
    return "";
  }
  const std::size_t from = at + k.size();
  return json.substr(from, json.find('"', from) - from);
}

// The number `text` holds, NaN where it holds none ("-": the page had nothing to show).
double as_number(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' ? v : NAN;
}

// `json` from just after the keys `path`, found in turn ({"last_by_vehicle", "1"}: from vehicle
// 1's part of last_by_vehicle on); empty, and a failure, where one is missing.
std::string peer_part(const std::string& json, std::initializer_list<std::string> path) {
  std::size_t at = 0;
  for (const auto& key : path) {
    at = json.find("\"" + key + "\":", at);
    if (at == std::string::npos) {
      ADD_FAILURE() << "no " << key << " in the peer's output";
      return "";
    }
    at += key.size() + 3;
  }
  return json.substr(at);
}

TEST(LiveMonitor, FoxglovesProtocolClientGetsEveryVehicleEachWithinItsRateAndTheSimsValues) {
  ASSERT_FALSE(std::string(EVTOL_NODE_EXE).empty()) << "node was not found when the build was configured";
  ASSERT_TRUE(fs::exists(test::source_path("tests/peers/node_modules/@foxglove/ws-protocol")))
      << "@foxglove/ws-protocol is not installed in tests/peers (deploy/bootstrap.sh runs npm ci there)";
  Dir d;
  std::string json;
  {
    LiveRun run(d);
    ASSERT_NE(run.monitor.log().find("ws://127.0.0.1:" + run.port), std::string::npos) << run.monitor.log();
    std::this_thread::sleep_for(std::chrono::seconds(1));
    test::Process client({EVTOL_NODE_EXE, test::source_path("tests/peers/foxglove_ws_check.js"), run.port, "4",
                          d / "ws.json"},
                         d / "client.log");
    ASSERT_EQ(client.wait(60.0), 0) << client.log();
    json = test::read_text_file(d / "ws.json");
  }
  EXPECT_NE(json.find("\"name\": \"evtol_monitor\""), std::string::npos) << json.substr(0, 1500);
  for (const char* topic : {"/evtol/state", "/evtol/actuators", "/evtol/sim_status", "/evtol/powertrain"}) {
    EXPECT_NE(json.find(std::string("\"topic\": \"") + topic + "\""), std::string::npos) << topic;
  }
  EXPECT_NE(json.find("\"schemaEncoding\": \"jsonschema\""), std::string::npos);
  EXPECT_NE(json.find("\"schemas_parse\": true"), std::string::npos);
  EXPECT_NE(json.find("\"timestamps_monotonic\": true"), std::string::npos);
  EXPECT_NE(json.find("\"errors\": []"), std::string::npos) << json.substr(0, 1500);
  // Both vehicles on every channel they publish (vehicle 2 has no controller: no commands).
  EXPECT_EQ(test::peer_list(json, "vehicle_ids"), (std::vector<long>{1, 2}));
  // 4 s at the default 25 Hz per vehicle (state, commands) and each sim's 5 Hz status. Each
  // vehicle has a budget of its own: each within it (no two states closer than its 40 ms by the
  // monitor's own timestamps), and the two together more than one budget allows.
  double states = 0;
  for (const char* id : {"1", "2"}) {
    const std::string counts = peer_part(json, {"counts_by_vehicle", id});
    states += test::peer_number(counts, "/evtol/state");
    EXPECT_GE(test::peer_number(counts, "/evtol/state"), 40) << "vehicle " << id;
    EXPECT_LE(test::peer_number(counts, "/evtol/state"), 4 * 25 + 5) << "vehicle " << id;
    EXPECT_GE(test::peer_number(counts, "/evtol/sim_status"), 10) << "vehicle " << id;
    // The powertrain once per frame (100 Hz), thinned to the same 25 Hz budget as the state.
    EXPECT_GE(test::peer_number(counts, "/evtol/powertrain"), 40) << "vehicle " << id;
    EXPECT_LE(test::peer_number(counts, "/evtol/powertrain"), 4 * 25 + 5) << "vehicle " << id;
    EXPECT_EQ(test::peer_number(peer_part(json, {"last_by_vehicle", id, "/evtol/powertrain"}), "vehicle_id"),
              std::stod(id));
    EXPECT_GE(test::peer_number(json, id, "state_min_interval_ms_by_vehicle"), 39.0) << "vehicle " << id;
    EXPECT_EQ(test::peer_number(peer_part(json, {"last_by_vehicle", id, "/evtol/state"}), "vehicle_id"),
              std::stod(id));
  }
  EXPECT_GT(states, 4 * 25 + 5) << "the vehicles share one rate budget";
  EXPECT_GE(test::peer_number(peer_part(json, {"counts_by_vehicle", "1"}), "/evtol/actuators"), 40);
  EXPECT_EQ(test::peer_number(peer_part(json, {"counts_by_vehicle", "2"}), "/evtol/actuators"), 0);
  // Vehicle 1's values are its sim's: its last state's height is the state log's for that frame.
  const std::string state1 = peer_part(json, {"last_by_vehicle", "1", "/evtol/state"});
  const double frame = test::peer_number(state1, "frame");
  const double height = test::peer_number(state1, "height_m");
  EXPECT_GT(height, 0.5) << "climbing on the echo controller";
  const auto log = test::read_state_log_csv(d / "state.csv");
  const std::size_t f = log.col("frame"), dn = log.col("d_m");
  bool found = false;
  for (const auto& r : log.rows) {
    if (r[f] != frame) continue;
    EXPECT_NEAR(height, -r[dn], 1e-8 * std::max(1.0, std::abs(r[dn])));
    found = true;
  }
  EXPECT_TRUE(found) << "frame " << frame << " is not in the state log";
  // Its powertrain (docs/model/powertrain.md): a state of charge within 0..100 %, and the bus at
  // the paper pack's voltage, 798 V full and about 684 V nominal (config/aircraft/paper_evtol.yaml),
  // so within 500..800 V however loaded.
  const std::string powertrain1 = peer_part(json, {"last_by_vehicle", "1", "/evtol/powertrain"});
  const double soc = test::peer_number(powertrain1, "state_of_charge_pct");
  EXPECT_GE(soc, 0.0);
  EXPECT_LE(soc, 100.0);
  const double bus = test::peer_number(powertrain1, "bus_voltage_v");
  EXPECT_GE(bus, 500.0);
  EXPECT_LE(bus, 800.0);
  EXPECT_GT(test::peer_number(powertrain1, "pack_power_kw"), 0.0) << "flying on its rotors: the pack delivers power";
  const std::string status1 = peer_part(json, {"last_by_vehicle", "1", "/evtol/sim_status"});
  EXPECT_EQ(peer_text(status1, "run_state"), "RUNNING");
  EXPECT_EQ(peer_text(status1, "command_owner"), "echo_controller");
  EXPECT_NE(status1.substr(0, status1.find(']')).find("\"evtol_monitor\""), std::string::npos)
      << "the sim lists the monitor among its peers";
  EXPECT_EQ(peer_text(peer_part(json, {"last_by_vehicle", "1", "/evtol/actuators"}), "controller"),
            "echo_controller");
  const std::string status2 = peer_part(json, {"last_by_vehicle", "2", "/evtol/sim_status"});
  EXPECT_EQ(peer_text(status2, "run_state"), "HOLDING");
  EXPECT_EQ(peer_text(status2, "command_owner"), "");
}

// The cells of the Vehicles table's row for `id` in the page check's output, as JSON text.
std::string table_row(const std::string& json, const std::string& id) {
  const std::string row = peer_part(json, {"vehicles", id});
  return row.substr(0, row.find(']'));
}

TEST(LiveMonitor, ThePageShowsEveryVehicleAndTheChosenOneLiveInHeadlessChromium) {
  ASSERT_TRUE(fs::exists("/usr/bin/chromium") && fs::exists("/usr/bin/chromedriver"))
      << "chromium and chromium-driver are not installed (deploy/bootstrap.sh installs them)";
  Dir d;
  std::string json;
  {
    LiveRun run(d);
    // Waits for vehicles 1 and 2 in the table, then chooses vehicle 2.
    test::Process page({"/usr/bin/python3", test::source_path("tests/peers/monitor_page_check.py"),
                        "http://127.0.0.1:" + run.port + "/", d / "page.json", d / "page.png", "60", "1,2", "2"},
                       d / "page.log");
    EXPECT_EQ(page.wait(120.0), 0) << page.log();
    json = test::read_text_file(d / "page.json");
  }
  ASSERT_FALSE(json.empty());
  // The table lists both vehicles, each with its own sim's run state and command owner.
  EXPECT_EQ(test::peer_list(json, "vehicle_ids"), (std::vector<long>{1, 2})) << json;
  EXPECT_NE(table_row(json, "1").find("\"RUNNING\""), std::string::npos) << json;
  EXPECT_NE(table_row(json, "1").find("\"echo_controller\""), std::string::npos) << json;
  EXPECT_NE(table_row(json, "2").find("\"HOLDING\""), std::string::npos) << json;
  // By default the cards show vehicle 1 (the lowest id of those on the domain when the page opened).
  const std::string cards = peer_part(json, {"text"});
  EXPECT_EQ(peer_text(cards, "shown-vehicle"), "1") << json;
  EXPECT_EQ(peer_text(cards, "connection"), "connected") << json;
  EXPECT_EQ(peer_text(cards, "run-state"), "RUNNING") << json;
  EXPECT_EQ(peer_text(cards, "mode"), "realtime") << json;
  EXPECT_EQ(peer_text(cards, "controller"), "echo_controller") << json;
  EXPECT_EQ(peer_text(cards, "armed"), "yes") << json;
  EXPECT_NE(peer_text(cards, "peers").find("echo_controller, evtol_monitor"), std::string::npos) << "peers" << json;
  const double height = as_number(peer_text(cards, "height"));
  EXPECT_GT(height, 0.5) << json;
  EXPECT_LT(height, 15.0) << json;
  // Its powertrain card: the bus at the paper pack's voltage and a state of charge in 0..100 %.
  const double bus = as_number(peer_text(cards, "pt-bus"));
  EXPECT_GE(bus, 500.0) << json;
  EXPECT_LE(bus, 800.0) << json;
  const double soc = as_number(peer_text(cards, "pt-soc"));
  EXPECT_GE(soc, 0.0) << json;
  EXPECT_LE(soc, 100.0) << json;
  EXPECT_TRUE(peer_text(cards, "pt-limited") == "yes" || peer_text(cards, "pt-limited") == "no") << json;
  EXPECT_GT(as_number(peer_text(cards, "pt-energy")), 0.0) << "flying: the pack has delivered energy" << json;
  for (const char* plot : {"attitude", "height", "speed", "tilt", "controls", "power"}) {
    EXPECT_GE(test::peer_number(json, plot, "points"), 20) << plot;
    EXPECT_GT(test::peer_number(json, plot, "blue_pixels"), 30) << plot << ": nothing drawn";
  }
  // The screenshot, read back by matplotlib: the page at its window size with the plot lines.
  EXPECT_EQ(test::peer_number(json, "width", "screenshot"), 1400);
  EXPECT_GT(test::peer_number(json, "blue_pixels", "screenshot"), 300);
  // Vehicle 2 chosen: the cards show its sim, holding on its gear with no controller, and the
  // plots its series only (no commands: an empty controls plot, not vehicle 1's).
  const std::string chosen = peer_part(json, {"switched", "text"});
  EXPECT_EQ(peer_text(chosen, "shown-vehicle"), "2") << json;
  EXPECT_EQ(peer_text(chosen, "run-state"), "HOLDING") << json;
  EXPECT_EQ(peer_text(chosen, "controller"), "-") << json;
  EXPECT_EQ(peer_text(chosen, "wow"), "yes") << json;
  EXPECT_LT(as_number(peer_text(chosen, "height")), 2.0) << "its reference point on the gear (vehicle 1's climbs)"
                                                         << json;
  EXPECT_EQ(test::peer_number(json, "controls", "switched"), 0) << json;
  // Its own powertrain, not vehicle 1's: a pack at its voltage that, held, has delivered nothing.
  EXPECT_GE(as_number(peer_text(chosen, "pt-bus")), 500.0) << json;
  EXPECT_EQ(peer_text(chosen, "pt-energy"), "0.000") << json;
  EXPECT_EQ(peer_text(peer_part(json, {"switched"}), "chosen_row"), "2") << json;
}

// Raw HTTP against the monitor; returns the status line.
std::string http(int port, const std::string& request) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return "no connection";
  }
  ::send(fd, request.data(), request.size(), MSG_NOSIGNAL);
  std::string reply;
  char buf[4096];
  for (ssize_t n; (n = ::recv(fd, buf, sizeof buf, 0)) > 0;) reply.append(buf, static_cast<std::size_t>(n));
  ::close(fd);
  return reply;
}

TEST(LiveMonitor, BadRequestsGetClearAnswersAndABusyPortIsRefused) {
  Dir d;
  const int port = test::test_port(1);
  test::Process monitor({EVTOL_MONITOR_EXE, "--port", std::to_string(port), "--domain",
                         std::to_string(test::test_domain())},
                        d / "monitor.log");
  for (int i = 0; i < 100 && monitor.log().find("ws://") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_EQ(http(port, "GET / HTTP/1.1\r\nHost: x\r\n\r\n").rfind("HTTP/1.1 200 OK", 0), 0u);
  EXPECT_EQ(http(port, "GET /nope HTTP/1.1\r\nHost: x\r\n\r\n").rfind("HTTP/1.1 404", 0), 0u);
  EXPECT_EQ(http(port, "POST / HTTP/1.1\r\nHost: x\r\n\r\n").rfind("HTTP/1.1 405", 0), 0u);
  EXPECT_EQ(http(port, "NONSENSE\r\n\r\n").rfind("HTTP/1.1 400", 0), 0u);
  // HTTP/1.1 without a Host header is a bad request (RFC 9112 3.2).
  EXPECT_EQ(http(port, "GET / HTTP/1.1\r\n\r\n").rfind("HTTP/1.1 400", 0), 0u);
  const std::string no_protocol = http(port,
                                       "GET / HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                                       "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n");
  EXPECT_EQ(no_protocol.rfind("HTTP/1.1 400", 0), 0u) << no_protocol;
  EXPECT_NE(no_protocol.find("expected Sec-WebSocket-Protocol: foxglove.websocket.v1"), std::string::npos);
  const std::string huge = http(port, "GET / HTTP/1.1\r\nX: " + std::string(20000, 'a'));
  EXPECT_EQ(huge.rfind("HTTP/1.1 431", 0), 0u) << huge.substr(0, 100);
  // The same head complete, in one write (websocketpp checked its limit only on a head that
  // had not ended yet: this one got 200), for the page and for a WebSocket upgrade.
  const std::string whole = http(port, "GET / HTTP/1.1\r\nHost: x\r\nX: " + std::string(20000, 'a') + "\r\n\r\n");
  EXPECT_EQ(whole.rfind("HTTP/1.1 431", 0), 0u) << whole.substr(0, 100);
  const std::string whole_ws =
      http(port, "GET / HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                 "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
                 "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\nX: " + std::string(20000, 'a') + "\r\n\r\n");
  EXPECT_EQ(whole_ws.rfind("HTTP/1.1 431", 0), 0u) << whole_ws.substr(0, 100);
  // The same port again: refused at start, naming it.
  test::Process second({EVTOL_MONITOR_EXE, "--port", std::to_string(port)}, d / "second.log");
  EXPECT_EQ(second.wait(30.0), 2);
  EXPECT_NE(second.log().find("cannot listen on 127.0.0.1:" + std::to_string(port)), std::string::npos)
      << second.log();
  // A number with junk after it is refused, not read as its leading digits.
  test::Process junk({EVTOL_MONITOR_EXE, "--port", "12abc"}, d / "junk.log");
  EXPECT_EQ(junk.wait(30.0), 2);
  EXPECT_NE(junk.log().find("--port: expected a number, got '12abc'"), std::string::npos) << junk.log();
  monitor.signal(SIGTERM);
  EXPECT_EQ(monitor.wait(10.0), 0) << monitor.log();
}

}  // namespace
}  // namespace evtol
