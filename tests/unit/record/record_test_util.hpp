// Helpers of the record/ and cli/ record tests: a fresh temporary path and a
// small synthetic scenario whose states are a known function of the step.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/scenario.hpp"
#include "core/simulator.hpp"

namespace uavsim::record::testing {

// A path in the temp directory, unique per test name and process; the file
// and its -wal/-shm companions are removed.
inline std::string TempRecordPath(const std::string& name) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("uavsim_" + name + "_" + std::to_string(getpid()) + ".db");
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(p.string() + suffix);
  return p.string();
}

// Two agents 100 m apart on the x axis, one way-point each.
inline core::Scenario TwoAgents() {
  core::Scenario s;
  s.name = "two_agents";
  s.dt_s = 0.5;
  for (int i = 0; i < 2; ++i) {
    core::AgentSpec a;
    a.name = i == 0 ? "A1" : "A2";
    a.position_enu_m = {100.0 * i, 0.0, 0.0};
    a.waypoints_enu_m = {{100.0 * i, 500.0, 0.0}};
    s.agents.push_back(a);
  }
  return s;
}

// Step k of TwoAgents: agents fly north at 10 m/s; A2 arrives at step 40.
inline core::StepRecord SyntheticStep(std::uint64_t k) {
  core::StepRecord rec;
  rec.step = k;
  for (std::uint32_t i = 0; i < 2; ++i) {
    core::AgentState s;
    s.id = i;
    s.position_enu_m = {100.0 * i, 5.0 * static_cast<double>(k), 0.1 * i};
    s.velocity_enu_mps = {0.0, 10.0, 0.0};
    s.attitude_rad = {0.0, 0.0, 1.5707963267948966};
    s.rates_radps = {0.001 * static_cast<double>(k), -0.0, 1.0 / 3.0};
    if (i == 1 && k >= 40) s.status = core::AgentStatus::kArrived;
    rec.states.push_back(s);
    rec.compute_us.push_back(k == 0 ? 0.0 : 10.0 + static_cast<double>(k) + i);
    core::Decision d;
    d.avoiding = k % 2 == 1;
    d.accel_cmd_radps2 = {0.0, 0.01 * static_cast<double>(k), -0.02};
    core::ObstacleDecision o;
    o.obstacle_id = 1 - i;
    o.tracked = k > 1;
    o.tau_s = core::Interval(1.0, 2.0);
    d.obstacles.push_back(o);
    rec.decisions.push_back(k == 0 ? core::Decision{} : d);
  }
  return rec;
}

}  // namespace uavsim::record::testing
