// dds/address_list: the multi-host address lists parse, or fail with a
// message naming the entry.
#include "dds/address_list.hpp"

#include <string>

#include <gtest/gtest.h>

namespace uavsim::dds {
namespace {

TEST(AddressList, ParsesHostsPortsAndDefaults) {
  const auto list = ParseAddressList(" 10.231.0.2:11811, host-a.example,uavsim_discovery_1:7000 ", 11811);
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[0], (HostPort{"10.231.0.2", 11811}));
  EXPECT_EQ(list[1], (HostPort{"host-a.example", 11811}));
  EXPECT_EQ(list[2], (HostPort{"uavsim_discovery_1", 7000}));
  EXPECT_EQ(ParseAddressList("192.168.1.1", 0)[0].port, 0);
  EXPECT_EQ(ToString(HostPort{"a", 0}), "a");
  EXPECT_EQ(ToString(HostPort{"a", 5}), "a:5");
}

void ExpectError(const std::string& text, const std::string& needle) {
  try {
    ParseAddressList(text, 0);
    ADD_FAILURE() << "no error for '" << text << "'";
  } catch (const AddressError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(AddressList, BadEntriesNameTheEntry) {
  ExpectError("10.0.0.300", "\"10.0.0.300\" is not an IPv4 address (an octet is above 255) (got 10.0.0.300)");
  ExpectError("10.0.0", "needs 4 octets");
  ExpectError("10.0.0.1.5", "needs 4 octets");
  ExpectError("0.0.0.0", "0.0.0.0 means any");
  ExpectError("10.0.0.1:0", "port outside 1..65535");
  ExpectError("10.0.0.1:70000", "port outside 1..65535");
  ExpectError("10.0.0.1:", "no valid port");
  ExpectError("10.0.0.1:8x", "no valid port");
  ExpectError(":7400", "no host");
  ExpectError("10.0.0.1,,10.0.0.2", "empty entry");
  ExpectError("", "empty address list");
  ExpectError("fe80::1", "IPv6");
  ExpectError("[::1]:7400", "IPv6");
  ExpectError("bad host", "character ' '");
  ExpectError("-bad.example", "starts or ends with '-'");
  ExpectError("a..b", "empty label");
}

TEST(AddressList, Ipv4LooksAreDigitsAndDotsOnly) {
  EXPECT_TRUE(LooksLikeIpv4("10.0.0.1"));
  EXPECT_TRUE(LooksLikeIpv4("10.0.0"));  // looks like one, and is then rejected as one
  EXPECT_FALSE(LooksLikeIpv4("10.0.0.1a"));
  EXPECT_FALSE(LooksLikeIpv4(""));
  EXPECT_THROW(ParseAddressList("10.0.0", 0), AddressError);
  EXPECT_EQ(ParseAddressList("host-1", 0)[0].host, "host-1") << "a name, not an address";
}

}  // namespace
}  // namespace uavsim::dds
