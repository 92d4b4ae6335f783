// libFuzzer target: any bytes as a client's message to the live monitor
// (io_adapters/monitor/foxglove_protocol.h), once as a text and once as a binary WebSocket
// message, then cut in two at a point taken from the input, as two messages on the same
// subscriptions (websocketpp frames, unmasks and checks UTF-8 before this; here the bytes
// are not even UTF-8). Each is answered, never thrown: every answer is a status message
// that parses as JSON, there are no more errors than answers, and the subscriptions name
// only advertised channels. Also our JSON string writer: any bytes make a string literal
// that parses.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "io_adapters/monitor/foxglove_protocol.h"
#include "io_adapters/monitor/json.h"

namespace {

using namespace evtol::monitor;

const std::vector<FoxgloveChannel> kChannels = {{1, "/a", "json", "A", "{}", "jsonschema"},
                                                {3, "/b", "json", "B", "{}", "jsonschema"}};

void check(ClientFrame frame, std::string_view bytes, Subscriptions& subs) {
  const ClientAnswer a = handle_client_message(frame, bytes, kChannels, subs);
  if (a.protocol_errors > a.texts.size()) std::abort();
  for (const std::string& t : a.texts) {
    const auto j = nlohmann::json::parse(t, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded() || !j.is_object() || j.value("op", "") != "status") std::abort();
  }
  for (const auto& [id, channel] : subs) {
    if (channel != 1 && channel != 3) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  Subscriptions subs;
  check(ClientFrame::kText, bytes, subs);
  check(ClientFrame::kBinary, bytes, subs);
  const std::size_t cut = size ? data[0] % (size + 1) : 0;
  check(ClientFrame::kText, bytes.substr(0, cut), subs);
  check(ClientFrame::kText, bytes.substr(cut), subs);
  if (nlohmann::json::parse(json_string(bytes), nullptr, false).is_discarded()) std::abort();
  return 0;
}
