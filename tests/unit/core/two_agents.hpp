// A test scenario of the core/ unit tests: two agents "A" and "B" at the
// origin, 0.25 s steps, both flying the same way-points.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/scenario.hpp"

namespace uavsim::core::testing {

inline Scenario TwoAgents(const std::vector<Eigen::Vector3d>& waypoints_enu_m) {
  Scenario s;
  s.name = "t";
  s.dt_s = 0.25;
  for (int i = 0; i < 2; ++i) {
    AgentSpec a;
    a.name = i ? "B" : "A";
    a.waypoints_enu_m = waypoints_enu_m;
    s.agents.push_back(a);
  }
  return s;
}

}  // namespace uavsim::core::testing
