// The live monitor's protocol pieces (io_adapters/monitor): SHA-1 and base64 against their
// standards' test vectors, the WebSocket handshake and frames against RFC 6455's examples,
// and the small JSON parser. The whole server is tested against @foxglove/ws-protocol and a
// browser in tests/integration/monitor_test.cpp.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io_adapters/monitor/json.h"
#include "io_adapters/monitor/sha1.h"
#include "io_adapters/monitor/websocket.h"

namespace evtol::monitor {
namespace {

std::string hex(const std::array<std::uint8_t, 20>& d) {
  static const char* k = "0123456789abcdef";
  std::string s;
  for (auto b : d) {
    s.push_back(k[b >> 4]);
    s.push_back(k[b & 15]);
  }
  return s;
}

TEST(Sha1, Fips180Vectors) {
  EXPECT_EQ(hex(sha1("abc")), "a9993e364706816aba3e25717850c26c9cd0d89d");
  EXPECT_EQ(hex(sha1("")), "da39a3ee5e6b4b0d3255bfef95601890afd80709");
  EXPECT_EQ(hex(sha1("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")),
            "84983e441c3bd26ebaae4aa1f95129e5e54670f1");
  EXPECT_EQ(hex(sha1(std::string(1000000, 'a'))), "34aa973cd4c4daa4f61eeb2bdbad27316534016f");
}

TEST(Base64, Rfc4648Vectors) {
  const std::vector<std::pair<std::string, std::string>> v = {
      {"", ""}, {"f", "Zg=="}, {"fo", "Zm8="}, {"foo", "Zm9v"}, {"foob", "Zm9vYg=="}, {"fooba", "Zm9vYmE="},
      {"foobar", "Zm9vYmFy"}};
  for (const auto& [in, out] : v) EXPECT_EQ(base64(in), out) << in;
}

TEST(WebSocket, HandshakeAcceptKeyOfRfc6455) {
  // RFC 6455 1.3: key "dGhlIHNhbXBsZSBub25jZQ==" -> "s3pPLMBiTxaQ9kYGzzhZRbK+xOo=".
  EXPECT_EQ(websocket_accept("dGhlIHNhbXBsZSBub25jZQ=="), "s3pPLMBiTxaQ9kYGzzhZRbK+xOo=");
  const HttpRequest r = parse_http_request(
      "GET /chat HTTP/1.1\r\nHost: server.example.com\r\nUpgrade: websocket\r\nConnection: keep-alive, Upgrade\r\n"
      "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Protocol: chat, foxglove.websocket.v1\r\n"
      "Sec-WebSocket-Version: 13\r\n\r\n");
  EXPECT_EQ(r.method, "GET");
  EXPECT_EQ(r.path, "/chat");
  EXPECT_TRUE(r.header_has("connection", "upgrade"));
  EXPECT_TRUE(r.header_has("sec-websocket-protocol", "foxglove.websocket.v1"));
  EXPECT_FALSE(r.header_has("sec-websocket-protocol", "foxglove"));
  EXPECT_EQ(r.header("sec-websocket-version"), "13");
  EXPECT_THROW(parse_http_request("GARBAGE\r\n\r\n"), ProtocolError);
  EXPECT_THROW(parse_http_request("GET / HTTP/1.1\r\nNoColonHere\r\n\r\n"), ProtocolError);
}

TEST(WebSocket, FramesOfRfc6455Section57) {
  // A single-frame unmasked text message "Hello" (as a server sends it).
  const auto f = websocket_frame(WsOpcode::kText, "Hello");
  EXPECT_EQ(f, (std::vector<std::uint8_t>{0x81, 0x05, 0x48, 0x65, 0x6c, 0x6c, 0x6f}));
  // 256 bytes and 64 KiB binary: the 16- and 64-bit length forms.
  const auto f256 = websocket_frame(WsOpcode::kBinary, std::string(256, 'x'));
  EXPECT_EQ(std::vector<std::uint8_t>(f256.begin(), f256.begin() + 4), (std::vector<std::uint8_t>{0x82, 0x7E, 0x01, 0x00}));
  const auto f64k = websocket_frame(WsOpcode::kBinary, std::string(65536, 'x'));
  EXPECT_EQ(std::vector<std::uint8_t>(f64k.begin(), f64k.begin() + 10),
            (std::vector<std::uint8_t>{0x82, 0x7F, 0, 0, 0, 0, 0, 1, 0, 0}));
  EXPECT_EQ(websocket_frame(WsOpcode::kText, std::string(125, 'x'))[1], 125);
  // A single-frame masked text message "Hello" (as a client sends it), split anywhere.
  const std::vector<std::uint8_t> masked = {0x81, 0x85, 0x37, 0xfa, 0x21, 0x3d, 0x7f, 0x9f, 0x4d, 0x51, 0x58};
  for (std::size_t cut = 0; cut <= masked.size(); ++cut) {
    WsParser p;
    auto a = p.push(masked.data(), cut);
    auto b = p.push(masked.data() + cut, masked.size() - cut);
    a.insert(a.end(), b.begin(), b.end());
    ASSERT_EQ(a.size(), 1u) << cut;
    EXPECT_EQ(a[0].op, WsOpcode::kText);
    EXPECT_EQ(a[0].payload, "Hello");
  }
}

// A masked client frame (mask 0x37fa213d, as in RFC 6455 5.7).
std::vector<std::uint8_t> client_frame(std::uint8_t b0, const std::string& payload) {
  const std::uint8_t mask[4] = {0x37, 0xfa, 0x21, 0x3d};
  std::vector<std::uint8_t> f;
  f.reserve(6 + payload.size());
  f.push_back(b0);
  f.push_back(static_cast<std::uint8_t>(0x80 | payload.size()));
  for (const std::uint8_t m : mask) f.push_back(m);
  for (std::size_t i = 0; i < payload.size(); ++i) f.push_back(static_cast<std::uint8_t>(payload[i]) ^ mask[i % 4]);
  return f;
}

TEST(WebSocket, ParserReassemblesFragmentsAndRefusesWhatTheRfcForbids) {
  WsParser p;
  auto a = client_frame(0x01, "Hel");  // text, not final
  auto ping = client_frame(0x89, "p");  // a control frame between fragments is allowed
  auto b = client_frame(0x80, "lo");   // continuation, final
  a.insert(a.end(), ping.begin(), ping.end());
  a.insert(a.end(), b.begin(), b.end());
  const auto m = p.push(a.data(), a.size());
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].op, WsOpcode::kPing);
  EXPECT_EQ(m[1].op, WsOpcode::kText);
  EXPECT_EQ(m[1].payload, "Hello");

  const std::vector<std::uint8_t> unmasked = {0x81, 0x05, 0x48, 0x65, 0x6c, 0x6c, 0x6f};
  EXPECT_THROW(WsParser().push(unmasked.data(), unmasked.size()), ProtocolError);
  const auto rsv = client_frame(0xC1, "x");
  EXPECT_THROW(WsParser().push(rsv.data(), rsv.size()), ProtocolError);
  const auto reserved_op = client_frame(0x83, "x");
  EXPECT_THROW(WsParser().push(reserved_op.data(), reserved_op.size()), ProtocolError);
  const auto stray = client_frame(0x80, "x");
  EXPECT_THROW(WsParser().push(stray.data(), stray.size()), ProtocolError);
  WsParser small(4);
  const auto big = client_frame(0x81, "12345");
  EXPECT_THROW(small.push(big.data(), big.size()), ProtocolError);
}

TEST(Json, ParsesTheClientMessagesAndSaysWhereItFails) {
  const JsonValue v = parse_json(R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3},{"id":1.5e0,"channelId":2}],
                                    "x":[true,false,null,"a\"b\u00e9"]})");
  ASSERT_NE(v.get("op"), nullptr);
  EXPECT_EQ(v.get("op")->string, "subscribe");
  ASSERT_EQ(v.get("subscriptions")->array.size(), 2u);
  EXPECT_EQ(v.get("subscriptions")->array[0].get("channelId")->number, 3.0);
  EXPECT_EQ(v.get("subscriptions")->array[1].get("id")->number, 1.5);
  EXPECT_EQ(v.get("x")->array[3].string, "a\"b\xc3\xa9");
  try {
    parse_json(R"({"op": "subscribe",})");
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("JSON at byte 19: expected a member name"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_json("[1, 2"), ProtocolError);
  // \u escapes: a surrogate pair is one code point (U+1F600, 4 bytes of UTF-8); broken ones are errors.
  EXPECT_EQ(parse_json(R"("\ud83d\ude00")").string, "\xF0\x9F\x98\x80");
  EXPECT_THROW(parse_json(R"("\ud83d")"), ProtocolError);
  EXPECT_THROW(parse_json(R"("\ude00")"), ProtocolError);
  EXPECT_THROW(parse_json(R"("\u12G4")"), ProtocolError);
  EXPECT_THROW(parse_json(std::string(40, '[') + std::string(40, ']')), ProtocolError);  // deeper than 32
  EXPECT_EQ(json_string("a\"\n\x01"), "\"a\\\"\\n\\u0001\"");
  EXPECT_EQ(json_number(0.1), "0.1");
  EXPECT_EQ(json_number(1.0 / 0.0), "null");
}

}  // namespace
}  // namespace evtol::monitor
