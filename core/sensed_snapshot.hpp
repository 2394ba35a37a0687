// What an agent needs of the others to sense them at step k, and how it
// rebuilds the lockstep's view of step k from it (hub delivery: the world
// sends one snapshot per tick instead of every agent reading every state).
//
// AgentController::Step observes another agent through its id, its status
// (active or not) and its position only (sensing.cpp: MeasureObstacle uses
// obstacle.position_enu_m; the radius comes from the scenario); obstacles
// beyond the sensor range are skipped before any noise is drawn. So a
// snapshot of the active agents' ids and positions, copied bit for bit from
// their published states, gives exactly the step that the full states give.
//
// SensedSnapshot: input the states at k (any order, any status); output the
// active ones as (id, position), in id order. StatesFromSensed: input a
// snapshot, the agent count n and the agent's own state; output n states in
// id order for ObservationsFor: the listed agents active at their positions,
// the agent itself as given, everyone else kLost (not observed). Throws
// std::invalid_argument on an id >= n, a repeated id, or a snapshot that
// lists `own` at another position (a world that altered a state).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/state.hpp"

namespace uavsim::core {

struct SensedAgent {
  std::uint32_t id = 0;
  Eigen::Vector3d position_enu_m = Eigen::Vector3d::Zero();
};

std::vector<SensedAgent> SensedSnapshot(const std::vector<AgentState>& at_k);

std::vector<AgentState> StatesFromSensed(const std::vector<SensedAgent>& sensed, std::size_t n, const AgentState& own);

}  // namespace uavsim::core
