// dds/participant_id: the participant id a new participant starts from skips
// ports a dead participant left behind.
#include "dds/participant_id.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <set>
#include <string>

namespace uavsim::dds {
namespace {

TEST(PortRule, WellKnownPortsOfTheRtpsSpecification) {
  const PortRule rule;
  EXPECT_EQ(rule.MetatrafficUnicast(0, 0), 7410u);
  EXPECT_EQ(rule.UserUnicast(0, 0), 7411u);
  EXPECT_EQ(rule.MetatrafficUnicast(170, 0), 49910u) << "as seen in /dev/shm/fastrtps_port49910";
  EXPECT_EQ(rule.MetatrafficUnicast(1, 3), 7400u + 250u + 10u + 6u);
}

TEST(PickParticipantId, LowestIdWithBothPortsFree) {
  const PortRule rule;
  std::set<std::uint32_t> taken;
  const auto free = [&](std::uint32_t p) { return taken.count(p) == 0; };
  EXPECT_EQ(PickParticipantId(rule, 5, 119, free), 0);
  taken.insert(rule.MetatrafficUnicast(5, 0));  // a dead participant's shared-memory port
  EXPECT_EQ(PickParticipantId(rule, 5, 119, free), 1);
  taken.insert(rule.UserUnicast(5, 1));  // only its user-data port left: not free either
  EXPECT_EQ(PickParticipantId(rule, 5, 119, free), 2);
}

TEST(PickParticipantId, NoneFreeLeavesTheChoiceToFastDds) {
  const PortRule rule;
  EXPECT_EQ(PickParticipantId(rule, 0, 119, [](std::uint32_t) { return false; }), -1);
  EXPECT_EQ(PickParticipantId(rule, 0, 3, [&](std::uint32_t p) { return p >= rule.MetatrafficUnicast(0, 4); }), -1)
      << "ids above max_id are never picked";
}

TEST(PortFreeOnThisHost, ASharedMemoryPortFileMakesThePortTaken) {
  // A port number far from any test domain's ports (domain 232 block ends at 65649).
  const std::uint32_t port = 65500;
  const std::string file = "/dev/shm/fastrtps_port" + std::to_string(port);
  std::remove(file.c_str());
  EXPECT_TRUE(PortFreeOnThisHost(port));
  { std::ofstream(file) << "x"; }
  EXPECT_FALSE(PortFreeOnThisHost(port));
  std::remove(file.c_str());
  EXPECT_FALSE(PortFreeOnThisHost(70000)) << "not a UDP port";
}

}  // namespace
}  // namespace uavsim::dds
