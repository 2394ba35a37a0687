// core/state: status names and the field-by-field equality of states.
#include "core/state.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace uavsim::core {
namespace {

TEST(AgentStatus, Names) {
  EXPECT_STREQ(ToString(AgentStatus::kActive), "active");
  EXPECT_STREQ(ToString(AgentStatus::kArrived), "arrived");
  EXPECT_STREQ(ToString(AgentStatus::kLost), "lost");
}

AgentState Sample() {
  AgentState s;
  s.id = 3;
  s.position_enu_m = {1, 2, 3};
  s.velocity_enu_mps = {4, 5, 6};
  s.attitude_rad = {0.1, 0.2, 0.3};
  s.rates_radps = {0.01, 0.02, 0.03};
  s.waypoint_index = 2;
  return s;
}

TEST(AgentState, EqualityComparesEveryField) {
  const AgentState a = Sample();
  EXPECT_TRUE(a == Sample());
  EXPECT_FALSE(a != Sample());
  // Each field on its own makes two states differ.
  std::vector<AgentState> changed(8, a);
  changed[0].id = 4;
  changed[1].position_enu_m.z() = std::nextafter(3.0, 4.0);
  changed[2].velocity_enu_mps.x() = -4;
  changed[3].attitude_rad.y() = 0.25;
  changed[4].rates_radps.z() = 0.0;
  changed[5].status = AgentStatus::kArrived;
  changed[6].waypoint_index = 1;
  changed[7].status = AgentStatus::kLost;
  for (std::size_t i = 0; i < changed.size(); ++i) {
    EXPECT_TRUE(a != changed[i]) << i;
    EXPECT_FALSE(a == changed[i]) << i;
  }
}

TEST(AgentState, OnlyActiveIsActive) {
  AgentState s;
  EXPECT_TRUE(s.IsActive());
  s.status = AgentStatus::kArrived;
  EXPECT_FALSE(s.IsActive());
  s.status = AgentStatus::kLost;
  EXPECT_FALSE(s.IsActive());
}

}  // namespace
}  // namespace uavsim::core
