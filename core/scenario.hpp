// A scenario: the agents, their way-points, the time step and limit, and the
// algorithm configuration. Plain data; the YAML loader (outside core) fills
// it and ValidateScenario checks its rules.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/config.hpp"
#include "core/state.hpp"

namespace uavsim::core {

struct AgentSpec {
  std::string name;
  double radius_m = 2.5;
  double speed_mps = 18.0;  // cruise speed (constant)
  Eigen::Vector3d position_enu_m = Eigen::Vector3d::Zero();
  // Initial direction of flight; its magnitude is ignored (speed_mps rules).
  Eigen::Vector3d velocity_enu_mps = Eigen::Vector3d::UnitX();
  std::vector<Eigen::Vector3d> waypoints_enu_m;
};

// Monte-Carlo perturbation of the initial state (ALGORITHM.md §9).
struct PerturbationConfig {
  double position_sigma_m = 1.0;    // per axis
  double velocity_sigma_mps = 1.0;  // per axis; heading follows the velocity
};

struct Scenario {
  std::string name;
  std::string description;
  double dt_s = 0.25;
  double duration_s = 120.0;
  double waypoint_tolerance_m = 2.0;  // t_wp: reached if distance <= r + t_wp
  std::uint64_t default_seed = 1;
  AlgorithmConfig algorithm;
  PerturbationConfig perturbation;
  std::vector<AgentSpec> agents;

  std::uint64_t StepCount() const;
};

// A broken rule of a scenario: the key path (e.g. "agents[1].radius_m") and
// what is wrong. Empty result = valid.
struct ScenarioIssue {
  std::string key_path;
  std::string message;
};
std::vector<ScenarioIssue> ValidateScenario(const Scenario& s);

// The initial true state of agent `index` (id = index), unperturbed.
AgentState InitialState(const AgentSpec& spec, std::uint32_t id);

// A copy of the scenario with initial positions and velocities perturbed as
// `perturbation` says, drawn from a generator seeded by `seed` alone.
Scenario Perturbed(const Scenario& s, std::uint64_t seed);

}  // namespace uavsim::core
