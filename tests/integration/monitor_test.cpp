// evtol_monitor as a process beside a realtime sim climbing on the echo controller: Foxglove's
// own protocol client (@foxglove/ws-protocol over `ws`, tests/peers) gets the three channels
// with the sim's values; headless Chromium (Debian's chromium + chromium-driver through
// python3-selenium) shows the page live, checked by what it says and by a screenshot; and
// bad requests get clear answers.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <string>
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

// A realtime sim, the echo controller climbing to 10 m, and the monitor on test_port(0).
struct LiveRun {
  const Dir& d;
  std::string domain = std::to_string(test::test_domain()), port = std::to_string(test::test_port(0));
  test::Process sim, monitor, controller;
  explicit LiveRun(const Dir& dir)
      : d(dir),
        sim({EVTOL_SIM_EXE, "--scenario", test::source_path("config/scenarios/paper_ground.yaml"), "--mode", "realtime",
             "--domain", domain, "--state-log", d / "state.csv"},
            d / "sim.log"),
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
    EXPECT_EQ(sim.wait(30.0), 0) << sim.log();
  }
};

TEST(LiveMonitor, FoxglovesProtocolClientGetsTheSimsChannelsAndValues) {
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
  for (const char* topic : {"/evtol/state", "/evtol/actuators", "/evtol/sim_status"}) {
    EXPECT_NE(json.find(std::string("\"topic\": \"") + topic + "\""), std::string::npos) << topic;
  }
  EXPECT_NE(json.find("\"schemaEncoding\": \"jsonschema\""), std::string::npos);
  EXPECT_NE(json.find("\"schemas_parse\": true"), std::string::npos);
  EXPECT_NE(json.find("\"timestamps_monotonic\": true"), std::string::npos);
  EXPECT_NE(json.find("\"errors\": []"), std::string::npos) << json.substr(0, 1500);
  // 4 s at the default 25 Hz (state, commands) and the sim's 5 Hz status.
  EXPECT_GE(test::peer_number(json, "/evtol/state", "counts"), 40);
  EXPECT_LE(test::peer_number(json, "/evtol/state", "counts"), 4 * 25 + 5);
  EXPECT_GE(test::peer_number(json, "/evtol/actuators", "counts"), 40);
  EXPECT_GE(test::peer_number(json, "/evtol/sim_status", "counts"), 10);
  // The values are the sim's: the last state's height is the state log's for that frame.
  const std::size_t last = json.find("\"last\"");
  ASSERT_NE(last, std::string::npos);
  const std::string tail = json.substr(last);
  const double frame = test::peer_number(tail, "frame", "/evtol/state");
  const double height = test::peer_number(tail, "height_m", "/evtol/state");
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
  EXPECT_NE(tail.find("\"run_state\": \"RUNNING\""), std::string::npos);
  EXPECT_NE(tail.find("\"controller\": \"echo_controller\""), std::string::npos);
  EXPECT_NE(tail.find("\"evtol_monitor\""), std::string::npos) << "the sim lists the monitor among its peers";
}

TEST(LiveMonitor, ThePageShowsTheVehicleLiveInHeadlessChromium) {
  ASSERT_TRUE(fs::exists("/usr/bin/chromium") && fs::exists("/usr/bin/chromedriver"))
      << "chromium and chromium-driver are not installed (deploy/bootstrap.sh installs them)";
  Dir d;
  std::string json;
  {
    LiveRun run(d);
    test::Process page({"/usr/bin/python3", test::source_path("tests/peers/monitor_page_check.py"),
                        "http://127.0.0.1:" + run.port + "/", d / "page.json", d / "page.png", "60"},
                       d / "page.log");
    EXPECT_EQ(page.wait(120.0), 0) << page.log();
    json = test::read_text_file(d / "page.json");
  }
  ASSERT_FALSE(json.empty());
  EXPECT_NE(json.find("\"connection\": \"connected\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"run-state\": \"RUNNING\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"mode\": \"realtime\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"controller\": \"echo_controller\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"armed\": \"yes\""), std::string::npos) << json;
  EXPECT_NE(json.find("echo_controller, evtol_monitor"), std::string::npos) << "peers" << json;
  const std::size_t h = json.find("\"height\": \"");
  ASSERT_NE(h, std::string::npos);
  const double height = std::stod(json.substr(h + 11));
  EXPECT_GT(height, 0.5) << json;
  EXPECT_LT(height, 15.0) << json;
  for (const char* plot : {"attitude", "height", "speed", "tilt", "controls"}) {
    EXPECT_GE(test::peer_number(json, plot, "points"), 20) << plot;
    EXPECT_GT(test::peer_number(json, plot, "blue_pixels"), 30) << plot << ": nothing drawn";
  }
  // The screenshot, read back by matplotlib: the page at its window size with the plot lines.
  EXPECT_EQ(test::peer_number(json, "width", "screenshot"), 1400);
  EXPECT_GT(test::peer_number(json, "blue_pixels", "screenshot"), 300);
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
