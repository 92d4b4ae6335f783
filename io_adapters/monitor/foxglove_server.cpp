// The Foxglove server's sockets: websocketpp 0.8.2 (HTTP, the RFC 6455 handshake, frames,
// masking, UTF-8 checks, ping/pong, the closing handshake) on standalone asio, one
// io_context run by run(). Our own acceptor, not websocketpp's listen(), so accepting can
// pause while 64 connections are open and after accept() ran out of descriptors.
//
// This file is compiled as C++17 (io_adapters/CMakeLists.txt): websocketpp 0.8.2 declares
// constructors with template-ids (`basic<concurrency, names>(...)`), which C++20 no longer
// allows ([diff.cpp17.class]/2; zaphoyd/websocketpp issues 991 and 1068, not fixed in a
// release). foxglove_server.h keeps websocketpp out of every other file.

#include "io_adapters/monitor/foxglove_server.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <map>
#include <mutex>
#include <stdexcept>

#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

namespace evtol::monitor {

namespace {

constexpr std::size_t kMaxBehind = 8u << 20;   // bytes queued to a client beyond which its messages are dropped
constexpr std::size_t kMaxConnections = 64;
constexpr std::size_t kMaxClientMessage = 1u << 20;  // a bigger client message is closed with 1009
constexpr std::size_t kMaxHttpBody = 64u << 10;
constexpr std::size_t kMaxQueued = 4096;  // published, not yet handed to the socket thread
constexpr int kListenBacklog = 64;

using WsServer = websocketpp::server<websocketpp::config::asio>;
using Connection = WsServer::connection_ptr;
using Hdl = websocketpp::connection_hdl;
namespace status = websocketpp::http::status_code;
namespace close_code = websocketpp::close::status;

void close_on_exec(int fd) { ::fcntl(fd, F_SETFD, ::fcntl(fd, F_GETFD) | FD_CLOEXEC); }

}  // namespace

struct FoxgloveServer::Impl {
  struct Outgoing {
    std::uint32_t channel;
    std::uint64_t t_ns;
    std::string payload;
  };

  Impl(std::string name_in, std::vector<FoxgloveChannel> channels_in, std::string page_in);
  void listen(const std::string& address, int port);
  void accept_next();
  void accept_later(std::chrono::milliseconds delay);
  bool on_validate(Hdl h);
  void on_open(Hdl h);
  void on_close(Hdl h);
  void on_http(Hdl h);
  void on_message(Hdl h, const WsServer::message_ptr& m);
  bool on_ping(Hdl h);
  void close_if_not_reading(const Connection& con);
  void drain();
  Connection connection(Hdl h) {
    websocketpp::lib::error_code ec;
    return ws.get_con_from_hdl(std::move(h), ec);
  }
  void count(std::uint64_t FoxgloveStats::*field, std::uint64_t n = 1) {
    if (n == 0) return;
    std::lock_guard<std::mutex> lock(stats_mutex);
    stats.*field += n;
  }

  asio::io_context io;
  asio::executor_work_guard<asio::io_context::executor_type> work = asio::make_work_guard(io);
  WsServer ws;
  asio::ip::tcp::acceptor acceptor{io};
  asio::steady_timer accept_timer{io};
  std::vector<std::weak_ptr<WsServer::connection_type>> accepted;  // until closed
  std::map<Hdl, Subscriptions, std::owner_less<Hdl>> clients;      // open WebSocket sessions
  const std::string name, page, session_id = std::to_string(::getpid());
  const std::vector<FoxgloveChannel> channels;

  std::mutex queue_mutex;
  std::deque<Outgoing> queue;
  bool drain_posted = false;
  mutable std::mutex stats_mutex;
  FoxgloveStats stats;
};

FoxgloveServer::Impl::Impl(std::string name_in, std::vector<FoxgloveChannel> channels_in, std::string page_in)
    : name(std::move(name_in)), page(std::move(page_in)), channels(std::move(channels_in)) {
  ws.init_asio(&io);
  // Quiet: what a client did wrong is answered and counted, not logged per connection
  // (websocketpp logs a peer that left mid-write as "fatal"); our own failures throw.
  ws.clear_access_channels(websocketpp::log::alevel::all);
  ws.clear_error_channels(websocketpp::log::elevel::all);
  ws.set_max_message_size(kMaxClientMessage);
  ws.set_max_http_body_size(kMaxHttpBody);
  ws.set_socket_init_handler([](Hdl, asio::ip::tcp::socket& s) {
    asio::error_code ignored;
    s.set_option(asio::ip::tcp::no_delay(true), ignored);
    close_on_exec(s.native_handle());
  });
  ws.set_validate_handler([this](Hdl h) { return on_validate(std::move(h)); });
  ws.set_open_handler([this](Hdl h) { on_open(std::move(h)); });
  ws.set_close_handler([this](Hdl h) { on_close(std::move(h)); });
  ws.set_http_handler([this](Hdl h) { on_http(std::move(h)); });
  ws.set_message_handler([this](Hdl h, WsServer::message_ptr m) { on_message(std::move(h), m); });
  ws.set_ping_handler([this](Hdl h, std::string) { return on_ping(std::move(h)); });
}

void FoxgloveServer::Impl::listen(const std::string& address, int port) {
  asio::error_code ec;
  const asio::ip::address_v4 ip = asio::ip::make_address_v4(address, ec);
  if (ec) throw std::runtime_error("monitor: '" + address + "' is not an IPv4 address");
  const std::string where = address + ":" + std::to_string(port);
  acceptor.open(asio::ip::tcp::v4(), ec);
  if (!ec) close_on_exec(acceptor.native_handle());
  if (!ec) acceptor.set_option(asio::ip::tcp::acceptor::reuse_address(true), ec);
  if (!ec) acceptor.bind({ip, static_cast<unsigned short>(port)}, ec);
  if (!ec) acceptor.listen(kListenBacklog, ec);
  if (ec) throw std::runtime_error("monitor: cannot listen on " + where + ": " + ec.message());
  accept_next();
}

void FoxgloveServer::Impl::accept_next() {
  // A connection counts until websocketpp has closed it and let it go.
  accepted.erase(std::remove_if(accepted.begin(), accepted.end(),
                                [](const auto& w) {
                                  const auto c = w.lock();
                                  return !c || c->get_state() == websocketpp::session::state::closed;
                                }),
                 accepted.end());
  if (accepted.size() >= kMaxConnections) return accept_later(std::chrono::milliseconds(50));
  const Connection con = ws.get_connection();
  if (!con) return accept_later(std::chrono::seconds(1));
  acceptor.async_accept(con->get_raw_socket(), [this, con](const asio::error_code& ec) {
    if (ec == asio::error::operation_aborted) return;  // the acceptor closed
    if (ec) {
      // Out of descriptors or memory (the pending connection stays queued): try again later
      // rather than spin on an accept that fails at once.
      return accept_later(std::chrono::seconds(1));
    }
    accepted.push_back(con);
    con->start();
    accept_next();
  });
}

void FoxgloveServer::Impl::accept_later(std::chrono::milliseconds delay) {
  accept_timer.expires_after(delay);
  accept_timer.async_wait([this](const asio::error_code& ec) {
    if (!ec) accept_next();
  });
}

namespace {

// The request's head as it came (request line, headers, blank line), in bytes. websocketpp
// checks its 16000-byte limit (http/constants.hpp, max_header_size) only while the head is
// still incomplete, so a longer head that arrives whole in one read got through; the limit is
// checked again here on the whole head.
std::size_t head_bytes(const WsServer::connection_type& con) {
  const auto& r = con.get_request();
  std::size_t n = r.get_method().size() + 1 + r.get_uri().size() + 1 + r.get_version().size() + 2 + 2;
  for (const auto& [name, value] : r.get_headers()) n += name.size() + 2 + value.size() + 2;
  return n;
}

bool head_too_large(WsServer::connection_type& con) {
  if (head_bytes(con) <= websocketpp::http::max_header_size) return false;
  con.set_status(status::request_header_fields_too_large);  // RFC 6585, 5
  con.replace_header("Content-Type", "text/plain");
  con.replace_header("Connection", "close");
  con.set_body("the request's head is " + std::to_string(head_bytes(con)) + " bytes, more than " +
               std::to_string(websocketpp::http::max_header_size) + "\n");
  return true;
}

}  // namespace

bool FoxgloveServer::Impl::on_validate(Hdl h) {
  const Connection con = connection(std::move(h));
  if (!con) return false;
  if (head_too_large(*con)) return false;
  const auto refuse = [&](const std::string& expected) {
    con->set_status(status::bad_request);
    con->replace_header("Content-Type", "text/plain");
    con->set_body("expected " + expected + "\n");
    return false;
  };
  // websocketpp also speaks the drafts before RFC 6455 (hixie-76, hybi-07/08); we do not.
  if (con->get_request_header("Sec-WebSocket-Version") != "13") {
    con->replace_header("Sec-WebSocket-Version", "13");  // RFC 6455 4.4: the version we understand
    return refuse("Sec-WebSocket-Version: 13 (RFC 6455)");
  }
  for (const std::string& p : con->get_requested_subprotocols()) {
    if (p != kFoxgloveSubprotocol) continue;
    websocketpp::lib::error_code ec;
    con->select_subprotocol(p, ec);
    return !ec;
  }
  return refuse(std::string("Sec-WebSocket-Protocol: ") + kFoxgloveSubprotocol);
}

void FoxgloveServer::Impl::on_open(Hdl h) {
  const Connection con = connection(h);
  if (!con) return;
  clients.emplace(h, Subscriptions{});
  count(&FoxgloveStats::clients);
  con->send(server_info_message(name, session_id), websocketpp::frame::opcode::text);
  con->send(advertise_message(channels), websocketpp::frame::opcode::text);
}

void FoxgloveServer::Impl::on_close(Hdl h) {
  clients.erase(h);
  if (const Connection con = connection(h)) {
    const auto code = con->get_local_close_code();
    if (code == close_code::protocol_error || code == close_code::invalid_payload ||
        code == close_code::message_too_big) {
      count(&FoxgloveStats::protocol_errors);
    }
  }
}

void FoxgloveServer::Impl::on_http(Hdl h) {
  const Connection con = connection(std::move(h));
  if (!con) return;
  const auto reply = [&](status::value code, const char* type, const std::string& body) {
    con->set_status(code);
    con->replace_header("Content-Type", type);
    con->replace_header("Cache-Control", "no-store");
    con->replace_header("Connection", "close");
    con->set_body(body);
  };
  const std::string resource = con->get_resource();
  if (head_too_large(*con)) {
    count(&FoxgloveStats::protocol_errors);
  } else if (con->get_request().get_method() != "GET") {
    con->replace_header("Allow", "GET");
    reply(status::method_not_allowed, "text/plain", "only GET\n");
  } else if (resource == "/" || resource == "/index.html") {
    count(&FoxgloveStats::pages_served);
    reply(status::ok, "text/html; charset=utf-8", page);
  } else {
    reply(status::not_found, "text/plain", "no " + resource + " here: the monitor page is /\n");
  }
}

void FoxgloveServer::Impl::on_message(Hdl h, const WsServer::message_ptr& m) {
  const auto it = clients.find(h);
  const Connection con = connection(std::move(h));
  if (it == clients.end() || !con) return;
  const bool binary = m->get_opcode() == websocketpp::frame::opcode::binary;
  const ClientAnswer a = handle_client_message(binary ? ClientFrame::kBinary : ClientFrame::kText, m->get_payload(),
                                               channels, it->second);
  count(&FoxgloveStats::protocol_errors, a.protocol_errors);
  for (const std::string& text : a.texts) con->send(text, websocketpp::frame::opcode::text);
  close_if_not_reading(con);
}

bool FoxgloveServer::Impl::on_ping(Hdl h) {
  const Connection con = connection(std::move(h));
  if (!con) return false;
  close_if_not_reading(con);
  return con->get_state() == websocketpp::session::state::open;  // true: answer with a pong
}

// A client whose answers (statuses, pongs) pile up beyond the limit sends without reading.
void FoxgloveServer::Impl::close_if_not_reading(const Connection& con) {
  if (con->get_buffered_amount() <= kMaxBehind || con->get_state() != websocketpp::session::state::open) return;
  websocketpp::lib::error_code ignored;
  con->close(close_code::policy_violation, "not reading what it is sent", ignored);
}

void FoxgloveServer::Impl::drain() {
  std::deque<Outgoing> batch;
  {
    std::lock_guard<std::mutex> lock(queue_mutex);
    batch.swap(queue);
    drain_posted = false;
  }
  std::uint64_t sent = 0, dropped = 0;
  std::vector<std::pair<Connection, std::uint32_t>> to;  // (client, subscription) of a message's channel
  for (const Outgoing& m : batch) {
    to.clear();
    for (const auto& [h, subs] : clients) {
      const Connection con = connection(h);
      if (!con || con->get_state() != websocketpp::session::state::open) continue;
      for (const auto& [sub, channel] : subs) {
        if (channel == m.channel) to.emplace_back(con, sub);
      }
    }
    for (const auto& [con, sub] : to) {
      if (con->get_buffered_amount() > kMaxBehind ||
          con->send(message_data(sub, m.t_ns, m.payload), websocketpp::frame::opcode::binary)) {
        ++dropped;
      } else {
        ++sent;
      }
    }
  }
  count(&FoxgloveStats::messages_sent, sent);
  count(&FoxgloveStats::messages_dropped, dropped);
}

FoxgloveServer::FoxgloveServer(const std::string& address, int port, std::string name,
                               std::vector<FoxgloveChannel> channels, std::string page_html)
    : impl_(std::make_unique<Impl>(std::move(name), std::move(channels), std::move(page_html))) {
  impl_->listen(address, port);
  port_ = impl_->acceptor.local_endpoint().port();
}

FoxgloveServer::~FoxgloveServer() {
  asio::error_code ignored;
  impl_->acceptor.close(ignored);
}

FoxgloveStats FoxgloveServer::stats() const {
  std::lock_guard<std::mutex> lock(impl_->stats_mutex);
  return impl_->stats;
}

void FoxgloveServer::publish(std::uint32_t channel_id, std::uint64_t timestamp_ns, std::string payload) {
  bool post = false;
  {
    std::lock_guard<std::mutex> lock(impl_->queue_mutex);
    if (impl_->queue.size() >= kMaxQueued) {  // the socket thread is stalled: newest wins
      impl_->queue.pop_front();
      impl_->count(&FoxgloveStats::messages_dropped);
    }
    impl_->queue.push_back({channel_id, timestamp_ns, std::move(payload)});
    post = !impl_->drain_posted;
    impl_->drain_posted = true;
  }
  if (post) asio::post(impl_->io, [impl = impl_.get()] { impl->drain(); });
}

void FoxgloveServer::run(const std::atomic<bool>& stop) {
  while (!stop.load()) {
    if (impl_->io.stopped()) impl_->io.restart();
    impl_->io.run_for(std::chrono::milliseconds(50));
  }
}

}  // namespace evtol::monitor
