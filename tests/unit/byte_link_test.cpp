// The links to a flight controller (io_adapters/link): the board end of a pseudo-
// terminal with a serial port opened on its link path, closed and reopened (the adapter
// reconnecting), and PX4's TCP convention on loopback, with the peer closing.

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "io_adapters/link/open_link.h"
#include "io_adapters/link/pty_link.h"
#include "io_adapters/link/tcp_link.h"
#include "io_adapters/link/serial_port.h"
#include "support/test_domain.h"

namespace evtol::io {
namespace {

std::vector<std::uint8_t> read_n(ByteLink& l, std::size_t n, int timeout_ms = 2000) {
  std::vector<std::uint8_t> out;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  std::uint8_t buf[256];
  while (out.size() < n && std::chrono::steady_clock::now() < until) {
    const std::size_t k = l.read(buf, 20);
    out.insert(out.end(), buf, buf + k);
  }
  return out;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (name + "_" + std::to_string(getpid()))).string();
}

TEST(PtyLink, AnAdapterOpensTheLinkPathClosesAndReconnects) {
  const std::string path = temp_path("evtol_pty");
  {
    PtyLink board(path);
    ASSERT_TRUE(std::filesystem::is_symlink(path));
    EXPECT_EQ(std::filesystem::read_symlink(path).string(), board.slave_path());
    // Nobody on the wire: reads time out, writes are dropped and counted.
    std::uint8_t buf[16];
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_EQ(board.read(buf, 30), 0u);
    EXPECT_GE(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(20));
    const std::vector<std::uint8_t> hello{0xFD, 1, 2, 3, 4};
    for (int round = 0; round < 2; ++round) {  // connect, disconnect, connect again
      SerialPort adapter(path, 921600);
      adapter.write(hello);
      EXPECT_EQ(read_n(board, hello.size()), hello);
      board.write(hello);
      EXPECT_EQ(read_n(adapter, hello.size()), hello);
    }
    EXPECT_EQ(board.read(buf, 30), 0u) << "the adapter has gone: a timeout, not an error";
  }
  EXPECT_FALSE(std::filesystem::exists(path)) << "the link path is removed with the board";
}

TEST(TcpLink, SimulatorListensAutopilotConnectsBytesCrossAndAPeerClosing) {
  const int port = test::test_port(1);
  std::unique_ptr<ByteLink> autopilot;
  std::thread t([&] { autopilot = open_link("tcp:127.0.0.1:" + std::to_string(port), 5000); });
  std::unique_ptr<ByteLink> sim = open_link("tcp-listen:127.0.0.1:" + std::to_string(port), 5000);
  t.join();
  ASSERT_TRUE(autopilot);
  const std::vector<std::uint8_t> frame(300, 0xAB);
  sim->write(frame);
  EXPECT_EQ(read_n(*autopilot, frame.size()), frame);
  autopilot->write(frame);
  EXPECT_EQ(read_n(*sim, frame.size()), frame);
  autopilot.reset();
  std::uint8_t buf[16];
  EXPECT_THROW(
      {
        for (int i = 0; i < 100; ++i) sim->read(buf, 20);
      },
      LinkError);
}

TEST(UdpLink, TheSimulatorSendsFirstAndTheAutopilotAnswersTheSender) {
  const int port = test::test_port(2);
  std::unique_ptr<ByteLink> autopilot = open_link("udp-bind:127.0.0.1:" + std::to_string(port), 100);
  const std::vector<std::uint8_t> early{9, 9};
  autopilot->write(early);  // no peer yet: dropped, not an error
  std::unique_ptr<ByteLink> sim = open_link("udp:127.0.0.1:" + std::to_string(port), 100);
  const std::vector<std::uint8_t> frame(200, 0x5A);
  sim->write(frame);
  EXPECT_EQ(read_n(*autopilot, frame.size()), frame);
  const std::vector<std::uint8_t> reply{1, 2, 3, 4};
  autopilot->write(reply);
  EXPECT_EQ(read_n(*sim, reply.size()), reply);
  EXPECT_THROW(open_link("udp-bind:127.0.0.1:" + std::to_string(port), 100), LinkError) << "the port is taken";
}

// A malformed spec is std::invalid_argument, read without opening anything (programs check
// their --link with it before they start); an unreachable peer is LinkError.
TEST(OpenLink, SpecsAreReadWithoutOpeningAnything) {
  EXPECT_THROW(parse_link_spec("bogus:xyz"), std::invalid_argument);
  EXPECT_THROW(parse_link_spec("tcp:127.0.0.1:0"), std::invalid_argument);
  EXPECT_THROW(parse_link_spec("tcp:127.0.0.1:12ab"), std::invalid_argument);
  const LinkSpec s = parse_link_spec("serial:/dev/ttyS99:115200");
  EXPECT_EQ(s.kind, LinkSpec::Kind::kSerial);
  EXPECT_EQ(s.path_or_host, "/dev/ttyS99");
  EXPECT_EQ(s.number, 115200);
  EXPECT_EQ(parse_link_spec("serial:/dev/ttyS99").number, 921600);
  const LinkSpec t = parse_link_spec("tcp-listen:127.0.0.1:4560");
  EXPECT_EQ(t.kind, LinkSpec::Kind::kTcpListen);
  EXPECT_EQ(t.number, 4560);
  EXPECT_THROW(open_link("tcp:127.0.0.1:1", 100), LinkError);
}

TEST(OpenLink, MalformedSpecsAndUnreachablePeersAreRefusedWithTheReason) {
  auto error = [](const std::string& spec) {
    try {
      open_link(spec, 100);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("usb0").find("expected serial:DEVICE[:BAUD]"), std::string::npos);
  EXPECT_NE(error("serial:/dev/ttyS99:abc").find("baud 'abc' is not a whole number"), std::string::npos);
  EXPECT_NE(error("serial:/nonexistent/tty:921600").find("cannot open"), std::string::npos);
  EXPECT_NE(error("tcp:localhost:4560").find("'localhost' is not an IPv4 address"), std::string::npos);
  EXPECT_NE(error("tcp:127.0.0.1:99999").find("port '99999' is not a whole number in 1..65535"), std::string::npos);
  EXPECT_NE(error("tcp-listen:127.0.0.1:notaport").find("port 'notaport' is not a whole number"), std::string::npos);
  EXPECT_NE(error("serial:/dev/ttyS99:12345").find("baud 12345 is not a termios rate"), std::string::npos);
  EXPECT_NE(error("serial::921600").find("the device is empty"), std::string::npos);
  EXPECT_NE(error("tcp:127.0.0.1:1").find("cannot connect within 100 ms"), std::string::npos);
  EXPECT_NE(error("udpx:127.0.0.1:14550").find("unknown kind 'udpx'"), std::string::npos);
  EXPECT_NE(error("udp:127.0.0.1").find("expected HOST:PORT"), std::string::npos);
}

}  // namespace
}  // namespace evtol::io
