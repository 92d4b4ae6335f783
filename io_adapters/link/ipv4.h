#pragma once
// An IPv4 socket address from a literal host and a port, for the TCP and UDP links;
// LinkError (prefixed by `what`) for a port outside 1..65535 or a host that is not an
// IPv4 literal (no name lookups: our configs use 127.0.0.1 or a bench's fixed addresses).

#include <arpa/inet.h>
#include <netinet/in.h>

#include <string>

#include "io_adapters/link/byte_link.h"

namespace evtol::io {

inline sockaddr_in ipv4_address(const std::string& host, int port, const std::string& what) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  if (port <= 0 || port > 65535) throw LinkError(what + ": port " + std::to_string(port) + " out of 1..65535");
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::inet_pton(AF_INET, host.c_str(), &a.sin_addr) != 1) {
    throw LinkError(what + ": '" + host + "' is not an IPv4 address");
  }
  return a;
}

}  // namespace evtol::io
