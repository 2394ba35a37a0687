// The true state of one UAV (ALGORITHM.md §1, paper Eq. 18) and its status.
//
// Frames: ENU global (x east, y north, z up), metres, seconds, radians.
// attitude_rad = (roll, pitch, yaw): yaw counter-clockwise from +x, pitch
// nose-up positive. The vehicle is a particle flying along its body x axis
// at constant speed, so velocity = speed * (cos p cos y, cos p sin y, sin p).
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace uavsim::core {

enum class AgentStatus : std::uint8_t {
  kActive = 0,   // flying its way-points
  kArrived = 1,  // reached its last way-point: removed from the run
  kLost = 2,     // stopped answering (distributed runs): removed from the run
};

const char* ToString(AgentStatus s);

struct AgentState {
  std::uint32_t id = 0;
  Eigen::Vector3d position_enu_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_enu_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d attitude_rad = Eigen::Vector3d::Zero();  // roll, pitch, yaw
  Eigen::Vector3d rates_radps = Eigen::Vector3d::Zero();   // Euler rates
  AgentStatus status = AgentStatus::kActive;
  std::uint32_t waypoint_index = 0;  // index of the way-point being flown to

  bool IsActive() const { return status == AgentStatus::kActive; }
};

bool operator==(const AgentState& a, const AgentState& b);
inline bool operator!=(const AgentState& a, const AgentState& b) { return !(a == b); }

}  // namespace uavsim::core
