// The Foxglove WebSocket protocol's messages without sockets (io_adapters/monitor/
// foxglove_protocol.h, spec: github.com/foxglove/ws-protocol docs/spec.md): what we send,
// read back by nlohmann::json, MESSAGE_DATA's byte layout, and how each kind of client
// message, good or malformed, is answered and counted. The server over sockets is
// websocket_test.cpp; Foxglove's own client and a browser are tests/integration/monitor_test.cpp.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io_adapters/monitor/foxglove_protocol.h"
#include "io_adapters/monitor/json.h"

namespace evtol::monitor {
namespace {

using nlohmann::json;

const std::vector<FoxgloveChannel> kChannels = {{1, "/a", "json", "A", "{}", "jsonschema"},
                                                {3, "/b", "json", "B", "{}", "jsonschema"}};

ClientAnswer text(const std::string& message, Subscriptions& subs) {
  return handle_client_message(ClientFrame::kText, message, kChannels, subs);
}

// The answer's statuses as (level, message); every answer must be a JSON status message.
std::vector<std::pair<int, std::string>> statuses(const ClientAnswer& a) {
  std::vector<std::pair<int, std::string>> out;
  for (const std::string& t : a.texts) {
    const json j = json::parse(t);
    EXPECT_EQ(j.at("op"), "status") << t;
    out.emplace_back(j.at("level").get<int>(), j.at("message").get<std::string>());
  }
  return out;
}

TEST(FoxgloveProtocol, OurMessagesReadBackAsTheSpecWritesThem) {
  const json info = json::parse(server_info_message("evtol_monitor", "42"));
  EXPECT_EQ(info.at("op"), "serverInfo");
  EXPECT_EQ(info.at("name"), "evtol_monitor");
  EXPECT_EQ(info.at("sessionId"), "42");
  EXPECT_TRUE(info.at("capabilities").is_array() && info.at("capabilities").empty());
  EXPECT_TRUE(info.at("supportedEncodings").is_array());
  EXPECT_TRUE(info.at("metadata").is_object());

  const json adv = json::parse(advertise_message(kChannels));
  EXPECT_EQ(adv.at("op"), "advertise");
  ASSERT_EQ(adv.at("channels").size(), 2u);
  EXPECT_EQ(adv.at("channels")[1].at("id"), 3);
  EXPECT_EQ(adv.at("channels")[1].at("topic"), "/b");
  EXPECT_EQ(adv.at("channels")[1].at("schemaName"), "B");
  EXPECT_EQ(adv.at("channels")[1].at("schemaEncoding"), "jsonschema");
  EXPECT_EQ(json::parse(advertise_message({})).at("channels"), json::array());

  const json st = json::parse(status_message(StatusLevel::kWarning, "careful \"now\""));
  EXPECT_EQ(st.at("level"), 1);
  EXPECT_EQ(st.at("message"), "careful \"now\"");
  // Text frames must be UTF-8: a name that is not gets U+FFFD, not an exception.
  EXPECT_EQ(json::parse(server_info_message("bad\xff", "1")).at("name"), "bad\xEF\xBF\xBD");
}

TEST(FoxgloveProtocol, MessageDataIsOpcodeSubscriptionTimestampPayloadLittleEndian) {
  const std::string m = message_data(0x04030201u, 0x0C0B0A0908070605ull, std::string("hi\0", 3));
  const std::string want =
      std::string("\x01\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0A\x0B\x0C", 13) + std::string("hi\0", 3);
  EXPECT_EQ(m, want);
  EXPECT_EQ(message_data(0, 0, "").size(), 13u);
}

TEST(FoxgloveProtocol, SubscribeAndUnsubscribeChangeTheSubscriptions) {
  Subscriptions subs;
  ClientAnswer a =
      text(R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":1},{"id":7,"channelId":3.0}]})", subs);
  EXPECT_TRUE(a.texts.empty());
  EXPECT_EQ(a.protocol_errors, 0u);
  EXPECT_EQ(subs, (Subscriptions{{0, 1}, {7, 3}}));
  a = text(R"({"op":"unsubscribe","subscriptionIds":[0, 99]})", subs);  // 99 was never subscribed: nothing to do
  EXPECT_TRUE(a.texts.empty());
  EXPECT_EQ(subs, (Subscriptions{{7, 3}}));
}

TEST(FoxgloveProtocol, EachBadSubscriptionIsAnErrorTheGoodOnesStillApply) {
  Subscriptions subs;
  const ClientAnswer a = text(R"({"op":"subscribe","subscriptions":[{"id":1.5,"channelId":1},{"id":-1,"channelId":1},
      {"id":"2","channelId":1},{"id":4294967296,"channelId":1},{"channelId":1},[],{"id":5,"channelId":2},
      {"id":4294967295,"channelId":1}]})",
                              subs);
  EXPECT_EQ(a.protocol_errors, 7u);
  const auto s = statuses(a);
  ASSERT_EQ(s.size(), 7u);
  for (const auto& [level, message] : s) EXPECT_EQ(level, 2) << message;
  EXPECT_NE(s[0].second.find("\"id\" and \"channelId\" as integers 0-4294967295"), std::string::npos) << s[0].second;
  EXPECT_NE(s[6].second.find("no channel 2"), std::string::npos) << s[6].second;
  EXPECT_EQ(subs, (Subscriptions{{4294967295u, 1}}));

  EXPECT_EQ(text(R"({"op":"subscribe"})", subs).protocol_errors, 1u);
  EXPECT_EQ(text(R"({"op":"subscribe","subscriptions":{}})", subs).protocol_errors, 1u);
  EXPECT_EQ(text(R"({"op":"unsubscribe","subscriptionIds":7})", subs).protocol_errors, 1u);
  EXPECT_EQ(text(R"({"op":"unsubscribe","subscriptionIds":[-3, 4294967295]})", subs).protocol_errors, 1u);
  EXPECT_TRUE(subs.empty());
}

TEST(FoxgloveProtocol, MalformedJsonIsAnErrorSayingWhere) {
  Subscriptions subs;
  for (const std::string& bad : {std::string(R"({"op": "subscribe",})"), std::string("[1, 2"), std::string(""),
                                 std::string("{\"op\":\"subscribe\"} x"), std::string("[1e400]"),
                                 std::string("\"\\ud83d\""), std::string("{\"op\":\"a\xff\"}")}) {
    const ClientAnswer a = text(bad, subs);
    EXPECT_EQ(a.protocol_errors, 1u) << bad;
    const auto s = statuses(a);
    ASSERT_EQ(s.size(), 1u) << bad;
    EXPECT_EQ(s[0].first, 2);
    EXPECT_EQ(s[0].second.rfind("bad client message: ", 0), 0u) << s[0].second;
  }
  EXPECT_NE(statuses(text(R"({"op": "subscribe",})", subs))[0].second.find("line 1, column 20"), std::string::npos);
  // Valid JSON that is not a message.
  for (const char* not_message : {"[]", "3", R"({"op":3})", R"({"subscriptions":[]})"}) {
    const auto s = statuses(text(not_message, subs));
    ASSERT_EQ(s.size(), 1u);
    EXPECT_NE(s[0].second.find("without an \"op\" string"), std::string::npos) << not_message;
  }
}

TEST(FoxgloveProtocol, NestingIsLimitedTo32Levels) {
  Subscriptions subs;
  const ClientAnswer ok = text(std::string(32, '[') + "1" + std::string(32, ']'), subs);
  ASSERT_EQ(ok.texts.size(), 1u);
  EXPECT_EQ(statuses(ok)[0].second.find("bad client message"), std::string::npos) << "32 levels parse";
  const auto deep = statuses(text(std::string(33, '[') + std::string(33, ']'), subs));
  ASSERT_EQ(deep.size(), 1u);
  EXPECT_NE(deep[0].second.find("nested deeper than 32"), std::string::npos) << deep[0].second;
  EXPECT_EQ(text(std::string(100000, '['), subs).protocol_errors, 1u);
}

TEST(FoxgloveProtocol, OperationsWeDoNotOfferAreAWarning) {
  Subscriptions subs;
  // 59 ASCII letters and a two-byte letter: the echo cut at 60 bytes splits it, and the
  // answer is still UTF-8 (a U+FFFD where the cut fell).
  const std::string op = std::string(59, 'a') + "\xC3\xA9";
  const ClientAnswer a = text(R"({"op":")" + op + R"("})", subs);
  EXPECT_EQ(a.protocol_errors, 0u);
  const auto s = statuses(a);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].first, 1);
  EXPECT_NE(s[0].second.find("is not supported by this server"), std::string::npos) << s[0].second;
  EXPECT_NE(s[0].second.find(std::string(59, 'a') + "\xEF\xBF\xBD"), std::string::npos) << s[0].second;
}

TEST(FoxgloveProtocol, BinaryClientMessages) {
  Subscriptions subs;
  const auto bin = [&](const std::string& b) {
    return handle_client_message(ClientFrame::kBinary, b, kChannels, subs);
  };
  ClientAnswer a = bin(std::string("\x01\x00\x00\x00\x00payload", 12));  // client MESSAGE_DATA: needs clientPublish
  EXPECT_EQ(a.protocol_errors, 0u);
  ASSERT_EQ(statuses(a).size(), 1u);
  EXPECT_EQ(statuses(a)[0].first, 1);
  EXPECT_NE(statuses(a)[0].second.find("not capabilities of this server"), std::string::npos);
  EXPECT_EQ(bin("\x02").protocol_errors, 0u);  // a service call request: needs services
  EXPECT_EQ(bin("").protocol_errors, 1u);
  a = bin("\x07zz");
  EXPECT_EQ(a.protocol_errors, 1u);
  EXPECT_NE(statuses(a)[0].second.find("unknown opcode 7"), std::string::npos);
}

TEST(FoxgloveProtocol, JsonTextOfOurValues) {
  EXPECT_EQ(json_string("a\"\n\x01"), "\"a\\\"\\n\\u0001\"");
  EXPECT_EQ(json_string("\xff"), "\"\xEF\xBF\xBD\"");
  EXPECT_EQ(json_number(0.1), "0.1");
  EXPECT_EQ(json_number(-2.5e-7), "-2.5e-07");
  EXPECT_EQ(json::parse(json_number(1.0 / 3.0)).get<double>(), 1.0 / 3.0) << "round trip";
  EXPECT_EQ(json_number(INFINITY), "null");
  EXPECT_EQ(json_number(NAN), "null");
}

}  // namespace
}  // namespace evtol::monitor
