#pragma once
// The Foxglove WebSocket protocol (foxglove.websocket.v1, github.com/foxglove/ws-protocol
// docs/spec.md) as our server speaks it, without sockets: the messages we send (serverInfo,
// advertise, status as JSON text; MESSAGE_DATA as binary) and the handling of what a client
// sends (subscribe and unsubscribe as JSON text; binary client messages are capabilities we
// do not advertise). JSON is nlohmann::json. The server (foxglove_server.h) moves these
// over WebSocket; the fuzz target (tests/fuzz/foxglove_parser_fuzz.cpp) feeds them anything.
//
// A malformed or invalid client message is a protocol error: answered with an error status
// saying what was wrong and what was expected, counted, never thrown.
// Compiled as C++17 as well (foxglove_server.cpp includes it).

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace evtol::monitor {

inline constexpr const char* kFoxgloveSubprotocol = "foxglove.websocket.v1";

struct FoxgloveChannel {
  std::uint32_t id = 0;
  std::string topic, encoding, schema_name, schema, schema_encoding;
};

// The spec's status levels.
enum class StatusLevel : int { kInfo = 0, kWarning = 1, kError = 2 };

// One client's subscriptions: subscription id (the client's choice) -> channel id.
using Subscriptions = std::map<std::uint32_t, std::uint32_t>;

// Server -> client, JSON text. Strings that are not UTF-8 have their bad bytes replaced
// (U+FFFD): the protocol's text frames must be UTF-8.
std::string server_info_message(const std::string& name, const std::string& session_id);
std::string advertise_message(const std::vector<FoxgloveChannel>& channels);
std::string status_message(StatusLevel level, const std::string& message);
// Server -> client, binary MESSAGE_DATA: opcode 0x01, subscription id (uint32 LE),
// timestamp (uint64 LE, ns), payload.
std::string message_data(std::uint32_t subscription_id, std::uint64_t timestamp_ns, std::string_view payload);

enum class ClientFrame { kText, kBinary };

// What the server answers one client message with.
struct ClientAnswer {
  std::vector<std::string> texts;    // JSON text messages to send back, in order
  std::uint64_t protocol_errors = 0;  // malformed or invalid parts of the message
};

// Applies one whole client message (a text or binary WebSocket message) to that client's
// subscriptions; channel ids are checked against `channels`. Client JSON is parsed strictly
// (RFC 8259, nested at most 32 deep). Never throws.
ClientAnswer handle_client_message(ClientFrame frame, std::string_view payload,
                                   const std::vector<FoxgloveChannel>& channels, Subscriptions& subscriptions);

}  // namespace evtol::monitor
