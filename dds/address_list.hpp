// The address lists of multi-host discovery (--discovery-server, --peers),
// parsed and checked without Fast DDS so that the launcher rejects a bad
// address before it starts any process.
//   discovery servers: HOST[:PORT][,HOST[:PORT]...]  (port default 11811;
//                      the i-th entry is the server started with `-i i`)
//   initial peers:     HOST[:PORT][,HOST[:PORT]...]  (no port: the well-known
//                      discovery ports of the domain's first participants)
// HOST is a dotted IPv4 address or a DNS name (resolved when the participant
// is created). IPv6 is not supported (the multi-host profiles are UDPv4).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace uavsim::dds {

// The port of `fastdds discovery` when none is given.
inline constexpr std::uint16_t kDefaultDiscoveryServerPort = 11811;

struct HostPort {
  std::string host;
  std::uint16_t port = 0;  // 0: none given
  bool operator==(const HostPort& o) const { return host == o.host && port == o.port; }
};

// A bad list: the message names the offending entry, e.g.
//   "10.0.0.300" is not an IPv4 address (an octet is above 255) (got 10.0.0.300)
class AddressError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Parses a comma-separated list (spaces around entries are ignored). An
// entry without a port gets `default_port`. Throws AddressError on an empty
// list or entry, a bad host, or a port outside 1..65535.
std::vector<HostPort> ParseAddressList(const std::string& text, std::uint16_t default_port);

// True if `host` is written as a dotted IPv4 address (digits and dots only).
bool LooksLikeIpv4(const std::string& host);

// "HOST:PORT" or "HOST" (port 0).
std::string ToString(const HostPort& address);

}  // namespace uavsim::dds
