// A state with awkward doubles (0.1 + 0.2, -0.0, subnormal-adjacent values)
// for the tests of the DDS boundary's conversions and validation.
#pragma once

#include <limits>

#include "core/agent_controller.hpp"
#include "core/state.hpp"

namespace uavsim::dds::test {

inline core::AgentState SomeState() {
  core::AgentState s;
  s.id = 3;
  s.position_enu_m = {0.1 + 0.2, -250.0, 1e-300};
  s.velocity_enu_mps = {12.727922061357855, -0.0, 3.0};
  s.attitude_rad = {0.01, -0.2, 3.141592653589793};
  s.rates_radps = {1e-17, 0.0, -0.5};
  s.status = core::AgentStatus::kArrived;
  s.waypoint_index = 2;
  return s;
}

// A decision with every kind of obstacle entry (intervals bounded, unbounded, empty).
inline core::Decision SomeDecision() {
  core::Decision d;
  d.avoiding = true;
  d.heading_error_rad = -0.25;
  d.elevation_error_rad = 0.125;
  d.accel_cmd_radps2 = {0.0, 0.1 + 0.2, -1e-9};
  core::ObstacleDecision a;
  a.obstacle_id = 0;
  a.tracked = a.threat = a.conflict = a.used = true;
  a.tau_s = core::Interval(1.5, std::numeric_limits<double>::infinity());
  a.r_res_m = core::Interval(-3.0, 7.25);
  core::ObstacleDecision b;
  b.obstacle_id = 2;
  b.head_on = true;  // intervals empty
  d.obstacles = {a, b};
  return d;
}

}  // namespace uavsim::dds::test
