#include "dds/discovery.hpp"

#include <sstream>

#include <arpa/inet.h>
#include <netdb.h>
#include <sys/socket.h>

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include "dds/address_list.hpp"

namespace uavsim::dds {

namespace {

using eprosima::fastdds::dds::DomainParticipantQos;
using eprosima::fastrtps::rtps::DiscoveryProtocol_t;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

// The IPv4 address of `host` (dotted as given, or resolved by name).
std::string ResolveIpv4(const std::string& option, const std::string& host) {
  if (LooksLikeIpv4(host)) return host;
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* result = nullptr;
  const int rc = ::getaddrinfo(host.c_str(), nullptr, &hints, &result);
  if (rc != 0 || result == nullptr) {
    throw DiscoveryError(option + ": cannot resolve host name \"" + host +
                         "\" to an IPv4 address: " + ::gai_strerror(rc) + " (got " + host + ")");
  }
  char text[INET_ADDRSTRLEN] = {};
  const auto* in = reinterpret_cast<const sockaddr_in*>(result->ai_addr);
  ::inet_ntop(AF_INET, &in->sin_addr, text, sizeof text);
  ::freeaddrinfo(result);
  return text;
}

Locator_t UdpLocator(const std::string& option, const std::string& host, std::uint32_t port) {
  Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  const std::string ip = ResolveIpv4(option, host);
  if (!IPLocator::setIPv4(locator, ip)) {
    throw DiscoveryError(option + ": \"" + host + "\" is not a usable IPv4 address (got " + ip + ")");
  }
  locator.port = port;
  return locator;
}

// The profile's UDPv4 transport; throws unless the profile is UDP only.
const eprosima::fastdds::rtps::UDPv4TransportDescriptor& UdpOnlyTransport(const DomainParticipantQos& qos,
                                                                          const std::string& profile) {
  const auto& transport = qos.transport();
  const eprosima::fastdds::rtps::UDPv4TransportDescriptor* udp = nullptr;
  bool shm = false;
  for (const auto& t : transport.user_transports) {
    if (dynamic_cast<const eprosima::fastdds::rtps::SharedMemTransportDescriptor*>(t.get()) != nullptr) shm = true;
    if (udp == nullptr) udp = dynamic_cast<const eprosima::fastdds::rtps::UDPv4TransportDescriptor*>(t.get());
  }
  if (transport.use_builtin_transports || shm || udp == nullptr) {
    throw DiscoveryError("participant profile '" + profile +
                         "' must be UDPv4 only (a UDPv4 userTransport, useBuiltinTransports false, no shared "
                         "memory): shared memory bypasses the network between containers and namespaces");
  }
  return *udp;
}

std::string JoinLocators(const std::vector<HostPort>& list) {
  std::ostringstream s;
  for (std::size_t i = 0; i < list.size(); ++i) s << (i ? "," : "") << ToString(list[i]);
  return s.str();
}

}  // namespace

const char* ParticipantProfileFor(const NodeOptions& options) {
  if (!options.discovery_server.empty()) return kDiscoveryClientProfile;
  if (!options.peers.empty()) return kInitialPeersProfile;
  return "uavsim.participant";
}

std::string ApplyDiscovery(const NodeOptions& options, int domain_id, DomainParticipantQos& qos) {
  if (!options.discovery_server.empty() && !options.peers.empty()) {
    throw DiscoveryError("--discovery-server and --peers exclude each other (got both: " + options.discovery_server +
                         " and " + options.peers + ")");
  }
  const std::string profile = ParticipantProfileFor(options);
  auto& builtin = qos.wire_protocol().builtin;
  if (!options.discovery_server.empty()) {
    std::vector<HostPort> servers;
    try {
      servers = ParseAddressList(options.discovery_server, kDefaultDiscoveryServerPort);
    } catch (const AddressError& e) {
      throw DiscoveryError(std::string("--discovery-server: ") + e.what());
    }
    const auto protocol = builtin.discovery_config.discoveryProtocol;
    if (protocol != DiscoveryProtocol_t::CLIENT && protocol != DiscoveryProtocol_t::SUPER_CLIENT) {
      throw DiscoveryError("participant profile '" + profile +
                           "' must set discoveryProtocol CLIENT or SUPER_CLIENT to use --discovery-server");
    }
    UdpOnlyTransport(qos, profile);
    for (std::size_t id = 0; id < servers.size(); ++id) {
      eprosima::fastdds::rtps::RemoteServerAttributes server;
      // The prefix `fastdds discovery -i ID` uses (as ROS_DISCOVERY_SERVER).
      if (!eprosima::fastdds::rtps::get_server_client_default_guidPrefix(static_cast<int>(id), server.guidPrefix)) {
        throw DiscoveryError("--discovery-server: at most 256 servers (got " + std::to_string(servers.size()) + ")");
      }
      server.metatrafficUnicastLocatorList.push_back(
          UdpLocator("--discovery-server", servers[id].host, servers[id].port));
      builtin.discovery_config.m_DiscoveryServers.push_back(server);
    }
    return "Discovery Server client of " + JoinLocators(servers) + " (profile " + profile + ", UDPv4 only)";
  }
  if (!options.peers.empty()) {
    std::vector<HostPort> peers;
    try {
      peers = ParseAddressList(options.peers, 0);
    } catch (const AddressError& e) {
      throw DiscoveryError(std::string("--peers: ") + e.what());
    }
    const auto& udp = UdpOnlyTransport(qos, profile);
    // A peer without a port: the discovery (metatraffic unicast) ports of
    // the first maxInitialPeersRange participants of the domain on that host.
    const auto& port = qos.wire_protocol().port;
    const std::uint32_t range = udp.maxInitialPeersRange;
    for (const auto& peer : peers) {
      Locator_t locator = UdpLocator("--peers", peer.host, peer.port);  // resolved once
      if (peer.port != 0) {
        builtin.initialPeersList.push_back(locator);
        continue;
      }
      for (std::uint32_t participant = 0; participant < range; ++participant) {
        const std::uint32_t p = port.portBase + port.domainIDGain * static_cast<std::uint32_t>(domain_id) +
                                port.offsetd1 + port.participantIDGain * participant;
        if (p > 65535) break;
        locator.port = p;
        builtin.initialPeersList.push_back(locator);
      }
    }
    return "initial peers " + JoinLocators(peers) + " (" + std::to_string(range) +
           " participants per host without a port; profile " + profile + ", UDPv4 only)";
  }
  return "";
}

}  // namespace uavsim::dds
