// Multi-host discovery settings without a network (the address lists
// themselves: tests/unit/dds/address_list_test.cpp): the CLI takes them from options
// or the environment and forwards them, and ApplyDiscovery turns them into
// the participant QoS of the shipped UDP-only profiles (and refuses a
// profile that is not UDP only).
#include <cstdlib>

#include <gtest/gtest.h>

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "dds/discovery.hpp"
#include "dds/node_options.hpp"
#include "dds/profiles.hpp"

namespace uavsim::dds {
namespace {

using eprosima::fastdds::dds::DomainParticipantFactory;
using eprosima::fastdds::dds::DomainParticipantQos;
using eprosima::fastrtps::rtps::IPLocator;

struct Parsed {
  NodeOptions options;
  bool ok = false;
  std::string error;
};

Parsed Parse(std::vector<std::string> args) {
  Parsed p;
  CLI::App app;
  AddSharedNodeOptions(app, p.options);
  std::vector<const char*> argv{"test"};
  for (const auto& a : args) argv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), const_cast<char**>(argv.data()));
    p.ok = true;
  } catch (const CLI::ParseError& e) {
    p.error = e.what();
  }
  return p;
}

TEST(NodeOptions, DiscoveryOptionsFromTheCommandLineAndForwarded) {
  ::unsetenv("UAVSIM_PEERS");
  ::unsetenv("UAVSIM_DISCOVERY_SERVER");
  const Parsed p = Parse({"--discovery-server", "10.1.2.3:11811"});
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.options.discovery_server, "10.1.2.3:11811");
  const auto fwd = ForwardedNodeArgs(p.options);
  EXPECT_EQ(fwd, (std::vector<std::string>{"--discovery-server", "10.1.2.3:11811"}));
  const Parsed q = Parse({"--peers", "a,b"});
  ASSERT_TRUE(q.ok) << q.error;
  EXPECT_EQ(ForwardedNodeArgs(q.options), (std::vector<std::string>{"--peers", "a,b"}));
  EXPECT_TRUE(ForwardedNodeArgs(NodeOptions{}).empty());
}

TEST(NodeOptions, EnvironmentFallbackAndErrors) {
  ::setenv("UAVSIM_PEERS", "10.9.9.9,10.9.9.8:7410", 1);
  const Parsed p = Parse({});
  ::unsetenv("UAVSIM_PEERS");
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.options.peers, "10.9.9.9,10.9.9.8:7410");

  ::setenv("UAVSIM_DISCOVERY_SERVER", "10.0.0.999", 1);
  const Parsed bad_env = Parse({});
  ::unsetenv("UAVSIM_DISCOVERY_SERVER");
  EXPECT_FALSE(bad_env.ok);
  EXPECT_NE(bad_env.error.find("10.0.0.999"), std::string::npos) << bad_env.error;

  const Parsed bad = Parse({"--peers", "10.0.0.1:99999"});
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.error.find("port outside"), std::string::npos) << bad.error;
  EXPECT_FALSE(Parse({"--peers", "10.0.0.1", "--discovery-server", "10.0.0.2"}).ok);
}

class Discovery : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { LoadProfiles(std::string(UAVSIM_SOURCE_DIR) + "/config/dds/uavsim_profiles.xml"); }
  static DomainParticipantQos QosFor(const NodeOptions& o) {
    DomainParticipantQos qos;
    EXPECT_EQ(DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(ParticipantProfileFor(o), qos),
              eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
        << ParticipantProfileFor(o);
    return qos;
  }
};

TEST_F(Discovery, DefaultModeChangesNothing) {
  NodeOptions o;
  EXPECT_STREQ(ParticipantProfileFor(o), "uavsim.participant");
  DomainParticipantQos qos = QosFor(o);
  const DomainParticipantQos before = qos;
  EXPECT_EQ(ApplyDiscovery(o, 5, qos), "");
  EXPECT_TRUE(qos == before);
}

// The default profile is UDPv4 only, like the multi-host ones: shared
// memory cost each process 2.4-5.2 MB of resident memory (issue 11's 25 MB,
// docs/PERFORMANCE.md section 13), and multicast discovery still finds
// every DDS participant on the network.
TEST_F(Discovery, DefaultProfileIsUdpOnlyWithoutSharedMemory) {
  NodeOptions o;
  const DomainParticipantQos qos = QosFor(o);
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  ASSERT_EQ(qos.transport().user_transports.size(), 1u);
  EXPECT_NE(
      dynamic_cast<const eprosima::fastdds::rtps::UDPv4TransportDescriptor*>(qos.transport().user_transports[0].get()),
      nullptr);
  EXPECT_TRUE(qos.wire_protocol().builtin.initialPeersList.empty());  // multicast discovery, as before
}

TEST_F(Discovery, InitialPeersExpandToTheDomainsDiscoveryPorts) {
  NodeOptions o;
  o.peers = "10.231.1.2,localhost:7777";
  EXPECT_STREQ(ParticipantProfileFor(o), kInitialPeersProfile);
  DomainParticipantQos qos = QosFor(o);
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  ASSERT_EQ(qos.transport().user_transports.size(), 1u);
  const auto* udp =
      dynamic_cast<const eprosima::fastdds::rtps::UDPv4TransportDescriptor*>(qos.transport().user_transports[0].get());
  ASSERT_NE(udp, nullptr);
  ASSERT_EQ(udp->maxInitialPeersRange, 32u);
  const std::string text = ApplyDiscovery(o, 121, qos);
  EXPECT_NE(text.find("initial peers 10.231.1.2,localhost:7777"), std::string::npos) << text;
  const auto& peers = qos.wire_protocol().builtin.initialPeersList;
  ASSERT_EQ(peers.size(), 33u);
  std::vector<std::uint32_t> ports;
  for (const auto& l : peers) ports.push_back(l.port);
  const std::uint32_t base = 7400 + 250 * 121 + 10;
  for (std::uint32_t i = 0; i < 32; ++i) EXPECT_EQ(ports[i], base + 2 * i);
  EXPECT_EQ(ports[32], 7777u);
  auto it = peers.begin();
  EXPECT_EQ(IPLocator::ip_to_string(*it), "10.231.1.2");
  std::advance(it, 32);
  EXPECT_EQ(IPLocator::ip_to_string(*it), "127.0.0.1");  // localhost resolved
}

TEST_F(Discovery, DiscoveryServerClientGetsTheServersInListOrder) {
  NodeOptions o;
  o.discovery_server = "10.231.0.2,10.231.0.3:12000";
  EXPECT_STREQ(ParticipantProfileFor(o), kDiscoveryClientProfile);
  DomainParticipantQos qos = QosFor(o);
  ApplyDiscovery(o, 120, qos);
  const auto& d = qos.wire_protocol().builtin.discovery_config;
  EXPECT_EQ(d.discoveryProtocol, eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT);
  ASSERT_EQ(d.m_DiscoveryServers.size(), 2u);
  eprosima::fastrtps::rtps::GuidPrefix_t id0, id1;
  eprosima::fastdds::rtps::get_server_client_default_guidPrefix(0, id0);
  eprosima::fastdds::rtps::get_server_client_default_guidPrefix(1, id1);
  const auto& s0 = d.m_DiscoveryServers.front();
  const auto& s1 = d.m_DiscoveryServers.back();
  EXPECT_EQ(s0.guidPrefix, id0);
  EXPECT_EQ(s1.guidPrefix, id1);
  ASSERT_EQ(s0.metatrafficUnicastLocatorList.size(), 1u);
  EXPECT_EQ(s0.metatrafficUnicastLocatorList.begin()->port, 11811u);
  EXPECT_EQ(IPLocator::ip_to_string(*s0.metatrafficUnicastLocatorList.begin()), "10.231.0.2");
  EXPECT_EQ(s1.metatrafficUnicastLocatorList.begin()->port, 12000u);
}

TEST_F(Discovery, RefusesProfilesThatAreNotUdpOnlyAndBadSettings) {
  NodeOptions o;
  o.peers = "10.0.0.1";
  DomainParticipantQos shm;  // Fast DDS defaults: builtin transports (SHM + UDP)
  EXPECT_THROW(ApplyDiscovery(o, 1, shm), DiscoveryError);

  NodeOptions ds;
  ds.discovery_server = "10.0.0.1";
  DomainParticipantQos simple = QosFor(o);  // UDP only but SIMPLE discovery
  try {
    ApplyDiscovery(ds, 1, simple);
    ADD_FAILURE() << "SIMPLE discovery accepted for a discovery-server client";
  } catch (const DiscoveryError& e) {
    EXPECT_NE(std::string(e.what()).find("CLIENT"), std::string::npos) << e.what();
  }

  NodeOptions unresolvable;
  unresolvable.peers = "no-such-host.invalid";
  DomainParticipantQos qos = QosFor(unresolvable);
  try {
    ApplyDiscovery(unresolvable, 1, qos);
    ADD_FAILURE() << "unresolvable host accepted";
  } catch (const DiscoveryError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot resolve host name \"no-such-host.invalid\""), std::string::npos)
        << e.what();
  }

  NodeOptions both;
  both.peers = "10.0.0.1";
  both.discovery_server = "10.0.0.2";
  DomainParticipantQos q2 = QosFor(both);
  EXPECT_THROW(ApplyDiscovery(both, 1, q2), DiscoveryError);
}

}  // namespace
}  // namespace uavsim::dds
