// One UAV's on-board loop: sense -> estimate -> avoid -> guide -> control ->
// integrate, for one lockstep step. The same class runs inside the in-process
// simulator and inside each distributed agent process, so both produce the
// same states bit for bit.
//
// Inputs per step: the agent's own true state at step k and the true states
// (with radii) of the other agents active at step k; the agent's sensors add
// noise from its own generator, seeded from (run seed, agent id).
// Output: its true state at step k+1 and the decision quantities of the step.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "core/config.hpp"
#include "core/free_heading.hpp"
#include "core/interval.hpp"
#include "core/ivec3.hpp"
#include "core/orca.hpp"
#include "core/resolution.hpp"
#include "core/rng.hpp"
#include "core/scenario.hpp"
#include "core/state.hpp"
#include "core/velocity_estimator.hpp"

namespace uavsim::core {

// Another agent as this agent's sensors see it: its true state and size.
struct Observed {
  AgentState state;
  double radius_m = 2.5;
};

// What the agent concluded about one obstacle this step.
struct ObstacleDecision {
  std::uint32_t obstacle_id = 0;
  bool tracked = false;   // a velocity estimate exists (false on first sight)
  bool threat = false;    // trigger on tau (Eq. 5)
  bool conflict = false;  // sup r_res > 0 (Eq. 7)
  bool head_on = false;   // symmetry breaking used
  bool used = false;      // its set took part in the final intersection
  Interval tau_s = Interval::Empty();
  Interval r_res_m = Interval::Empty();
};

struct Decision {
  bool avoiding = false;                                       // at least one conflict drove the command
  double heading_error_rad = 0.0;                              // commanded heading change (ENU yaw sense)
  double elevation_error_rad = 0.0;                            // commanded flight-path angle change
  Eigen::Vector3d accel_cmd_radps2 = Eigen::Vector3d::Zero();  // roll, pitch, yaw
  std::vector<ObstacleDecision> obstacles;
  // Free-heading resolution only (diagnostics; no effect on the command):
  // the way-point direction was blocked, every candidate was blocked (the
  // largest margin won), and the chosen candidate's least margin (m).
  bool preferred_blocked = false;
  bool all_blocked = false;
  double chosen_margin_m = 0.0;
};

struct StepOutput {
  AgentState next;
  Decision decision;
};

class AgentController {
 public:
  // `spec` and `algorithm` are fixed for the run; `seed` is the run seed.
  AgentController(std::uint32_t id, AgentSpec spec, AlgorithmConfig algorithm, double dt_s, double waypoint_tolerance_m,
                  std::uint64_t seed);

  // One step. `own` must be this agent's state (id matches) and active;
  // `others` must not contain this agent. Throws std::invalid_argument on a
  // broken precondition.
  StepOutput Step(const AgentState& own, const std::vector<Observed>& others);

  std::uint32_t id() const { return id_; }
  const AgentSpec& spec() const { return spec_; }

 private:
  std::uint32_t id_;
  AgentSpec spec_;
  AlgorithmConfig algorithm_;
  double dt_s_;
  double waypoint_tolerance_m_;
  Rng rng_;
  // Eq. 19's process noise: a stream of its own, so that the sensor noise
  // (rng_) is the same with it on or off.
  static constexpr std::uint64_t kProcessNoiseStream = 0x77'6b'00'19;
  Rng process_rng_;
  std::vector<CandidateOffset> grid_;  // free-heading candidates, built once
  std::map<std::uint32_t, VelocityEstimator> tracks_;
  Eigen::Vector3d own_travel_m_ = Eigen::Vector3d::Zero();  // sum of own velocity x dt (EstimatorFrame)
  // Scratch lists of Step, kept so that their storage is reused (no state
  // carries over: Step clears each before use).
  std::vector<const Observed*> order_;
  std::vector<std::uint32_t> seen_;
  std::vector<AvoidanceSet> sets_;
  std::vector<ConeObstacle> cones_;
  std::vector<OrcaPlane> planes_;
  std::vector<std::size_t> cone_index_;
  bool has_prev_error_ = false;
  Eigen::Vector2d prev_error_ = Eigen::Vector2d::Zero();  // pitch, yaw
};

}  // namespace uavsim::core
