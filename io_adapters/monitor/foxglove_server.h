#pragma once
// A server of the Foxglove WebSocket protocol (foxglove.websocket.v1, as Foxglove Studio and
// @foxglove/ws-protocol speak it; the messages are foxglove_protocol.h): on connect,
// serverInfo and the advertised channels; the client subscribes to channels; each published
// message goes to each subscription as a binary MESSAGE_DATA frame. The same port serves a
// page of our own over plain HTTP (GET /), which talks the same protocol from the browser.
// WebSocket (RFC 6455) and HTTP are websocketpp's, on standalone asio; one thread runs the
// sockets (run()); publish() may be called from any thread. A client that falls more than
// 8 MB behind loses messages (counted), never blocks the others; one that sends without
// reading is closed; at most 64 connections at once (more wait to be accepted). No DDS here.

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "io_adapters/monitor/foxglove_protocol.h"

namespace evtol::monitor {

struct FoxgloveStats {
  // protocol_errors: malformed or invalid client messages (each answered with an error
  // status) and connections closed for a WebSocket protocol error (close codes 1002, 1007,
  // 1009, either side).
  std::uint64_t clients = 0, pages_served = 0, messages_sent = 0, messages_dropped = 0, protocol_errors = 0;
};

class FoxgloveServer {
 public:
  // Binds and listens on address:port (IPv4; port 0: any free port, see port()). Throws
  // std::runtime_error naming the address.
  FoxgloveServer(const std::string& address, int port, std::string name, std::vector<FoxgloveChannel> channels,
                 std::string page_html);
  ~FoxgloveServer();
  FoxgloveServer(const FoxgloveServer&) = delete;
  FoxgloveServer& operator=(const FoxgloveServer&) = delete;

  int port() const { return port_; }
  void publish(std::uint32_t channel_id, std::uint64_t timestamp_ns, std::string payload);
  // Serves until `stop` is set (checked every 50 ms).
  void run(const std::atomic<bool>& stop);
  FoxgloveStats stats() const;

 private:
  struct Impl;  // websocketpp lives in foxglove_server.cpp only (it is compiled as C++17)
  std::unique_ptr<Impl> impl_;
  int port_ = 0;
};

}  // namespace evtol::monitor
