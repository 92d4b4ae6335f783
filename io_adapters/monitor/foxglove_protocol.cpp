#include "io_adapters/monitor/foxglove_protocol.h"

#include <cmath>
#include <exception>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace evtol::monitor {

namespace {

using nlohmann::json;
using nlohmann::ordered_json;

constexpr int kMaxDepth = 32;
constexpr std::size_t kMaxEcho = 60;  // bytes of a client's string quoted back in a status

// Our messages keep their members in the spec's order (ordered_json); bytes that are not
// UTF-8 become U+FFFD instead of throwing.
std::string dump(const ordered_json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

class TooDeep : public std::runtime_error {
 public:
  TooDeep() : std::runtime_error("JSON nested deeper than " + std::to_string(kMaxDepth) + " levels") {}
};

// nlohmann's message without its "[json.exception.parse_error.101] " tag.
std::string plain(const json::exception& e) {
  const std::string w = e.what();
  const std::size_t tag = w.find("] ");
  return tag == std::string::npos ? w : w.substr(tag + 2);
}

// A client-chosen id: an integer 0-4294967295 (3, or 3.0 written as a float; not -1, 1.5,
// 1e10 or "3"), or false.
bool as_id(const json* v, std::uint32_t& out) {
  if (!v) return false;
  if (v->is_number_unsigned()) {
    const auto u = v->get<std::uint64_t>();
    if (u > 0xFFFFFFFFu) return false;
    out = static_cast<std::uint32_t>(u);
    return true;
  }
  if (v->is_number_integer()) {  // signed: only "-0" is an id
    out = 0;
    return v->get<std::int64_t>() == 0;
  }
  if (v->is_number_float()) {
    const double d = v->get<double>();
    if (!(d >= 0.0 && d <= 4294967295.0) || d != std::floor(d)) return false;
    out = static_cast<std::uint32_t>(d);
    return true;
  }
  return false;
}

const json* member(const json& object, const char* key) {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

struct Answering {
  ClientAnswer a;
  void error(const std::string& message) {
    a.texts.push_back(status_message(StatusLevel::kError, message));
    ++a.protocol_errors;
  }
  void warning(const std::string& message) { a.texts.push_back(status_message(StatusLevel::kWarning, message)); }
};

void subscribe(const json& m, const std::vector<FoxgloveChannel>& channels, Subscriptions& subs, Answering& out) {
  const json* list = member(m, "subscriptions");
  if (!list || !list->is_array()) {
    out.error("subscribe: expected \"subscriptions\": [{\"id\", \"channelId\"}, ...]");
    return;
  }
  for (const json& s : *list) {
    std::uint32_t sub_id = 0, channel_id = 0;
    if (!s.is_object() || !as_id(member(s, "id"), sub_id) || !as_id(member(s, "channelId"), channel_id)) {
      out.error("subscribe: each subscription needs \"id\" and \"channelId\" as integers 0-4294967295");
      continue;
    }
    bool known = false;
    for (const auto& k : channels) known = known || k.id == channel_id;
    if (!known) {
      out.error("subscribe: no channel " + std::to_string(channel_id) + " (see the advertise message)");
      continue;
    }
    subs[sub_id] = channel_id;
  }
}

void unsubscribe(const json& m, Subscriptions& subs, Answering& out) {
  const json* list = member(m, "subscriptionIds");
  if (!list || !list->is_array()) {
    out.error("unsubscribe: expected \"subscriptionIds\": [id, ...]");
    return;
  }
  for (const json& v : *list) {
    std::uint32_t id = 0;
    if (!as_id(&v, id)) {
      out.error("unsubscribe: subscription ids are integers 0-4294967295");
      continue;
    }
    subs.erase(id);  // an id not subscribed: nothing to do
  }
}

void text_message(std::string_view text, const std::vector<FoxgloveChannel>& channels, Subscriptions& subs,
                  Answering& out) {
  json m;
  try {
    // The callback sees each object and array as it opens (the outermost at depth 0): the
    // limit keeps a hostile message from building a deep tree.
    m = json::parse(text, [](int depth, json::parse_event_t event, json&) {
      const bool opens = event == json::parse_event_t::object_start || event == json::parse_event_t::array_start;
      if (opens && depth >= kMaxDepth) throw TooDeep();
      return true;
    });
  } catch (const json::exception& e) {
    out.error("bad client message: " + plain(e));
    return;
  } catch (const TooDeep& e) {
    out.error(std::string("bad client message: ") + e.what());
    return;
  }
  const json* op = m.is_object() ? member(m, "op") : nullptr;
  if (!op || !op->is_string()) {
    out.error("client message without an \"op\" string (expected a JSON object such as {\"op\":\"subscribe\",...})");
    return;
  }
  const auto& name = op->get_ref<const std::string&>();
  if (name == "subscribe") {
    subscribe(m, channels, subs, out);
  } else if (name == "unsubscribe") {
    unsubscribe(m, subs, out);
  } else {
    out.warning("operation '" + name.substr(0, kMaxEcho) + "' is not supported by this server (capabilities: none)");
  }
}

void binary_message(std::string_view payload, Answering& out) {
  if (payload.empty()) {
    out.error("binary client message without an opcode byte");
    return;
  }
  const auto op = static_cast<unsigned char>(payload[0]);
  if (op == 0x01 || op == 0x02) {
    out.warning(std::string(op == 0x01 ? "client message data (clientPublish)" : "service call requests (services)") +
                " are not capabilities of this server");
    return;
  }
  out.error("binary client message with unknown opcode " + std::to_string(op) +
            " (the spec's are 0x01 message data and 0x02 service call request)");
}

}  // namespace

std::string server_info_message(const std::string& name, const std::string& session_id) {
  return dump({{"op", "serverInfo"},
               {"name", name},
               {"capabilities", ordered_json::array()},
               {"supportedEncodings", ordered_json::array()},
               {"metadata", ordered_json::object()},
               {"sessionId", session_id}});
}

std::string advertise_message(const std::vector<FoxgloveChannel>& channels) {
  ordered_json list = ordered_json::array();
  for (const auto& c : channels) {
    list.push_back({{"id", c.id},
                    {"topic", c.topic},
                    {"encoding", c.encoding},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema},
                    {"schemaEncoding", c.schema_encoding}});
  }
  return dump({{"op", "advertise"}, {"channels", std::move(list)}});
}

std::string status_message(StatusLevel level, const std::string& message) {
  return dump({{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}});
}

std::string message_data(std::uint32_t subscription_id, std::uint64_t timestamp_ns, std::string_view payload) {
  std::string body(13, '\0');
  body[0] = 0x01;
  for (int k = 0; k < 4; ++k) body[1 + k] = static_cast<char>((subscription_id >> (8 * k)) & 0xFFu);
  for (int k = 0; k < 8; ++k) body[5 + k] = static_cast<char>((timestamp_ns >> (8 * k)) & 0xFFu);
  body.append(payload.data(), payload.size());
  return body;
}

ClientAnswer handle_client_message(ClientFrame frame, std::string_view payload,
                                   const std::vector<FoxgloveChannel>& channels, Subscriptions& subscriptions) {
  Answering out;
  try {
    if (frame == ClientFrame::kText) {
      text_message(payload, channels, subscriptions, out);
    } else {
      binary_message(payload, out);
    }
  } catch (const std::exception& e) {  // out of memory; nothing else throws here
    out.error(std::string("client message not handled: ") + e.what());
  }
  return out.a;
}

}  // namespace evtol::monitor
