// Sensor emulation (paper §II-A, Eqs. 1-2, Table II).
//
// From the true states, the observer's camera measures the azimuth, elevation
// and angular width of the obstacle in its body frame and the range-finder its
// range; each gets Gaussian noise and becomes the interval measurement +- k
// sigma. The position box (Eq. 1) is formed in the body frame with interval
// trigonometry and rotated back to an agent-centred frame with ENU axes using
// the agent's own attitude. The radius box follows Eq. 2. Own velocity and
// position boxes are truth + noise +- k sigma per axis.
#pragma once

#include <Eigen/Core>

#include "core/config.hpp"
#include "core/ivec3.hpp"
#include "core/rng.hpp"
#include "core/state.hpp"

namespace uavsim::core {

struct OwnMeasurement {
  IVec3 position_enu_m;
  IVec3 velocity_enu_mps;
};

struct ObstacleMeasurement {
  IVec3 relative_position_m;  // [S_b]: agent-centred, ENU axes
  Interval radius_m;          // [r_b]
  double true_range_m;        // for the range gate only (not used by the algorithm)
};

// Body-to-ENU rotation for attitude (roll, pitch, yaw), ZYX Euler angles.
Eigen::Matrix3d BodyToEnu(const Eigen::Vector3d& attitude_rad);

// Draws 6 normals from `rng` (position then velocity, x y z).
OwnMeasurement MeasureOwn(const AgentState& own, const SensorConfig& sensor, Rng& rng);

// Draws 4 normals from `rng` (azimuth, elevation, width, range). The caller
// gates by range first. Throws std::invalid_argument if the two centres
// coincide.
ObstacleMeasurement MeasureObstacle(const AgentState& own, const AgentState& obstacle, double obstacle_radius_m,
                                    const SensorConfig& sensor, Rng& rng);
// The same with the observer's BodyToEnu(own.attitude_rad) given, so that a
// step that measures many obstacles rotates once (the same bits).
ObstacleMeasurement MeasureObstacle(const AgentState& own, const Eigen::Matrix3d& body_to_enu,
                                    const AgentState& obstacle, double obstacle_radius_m, const SensorConfig& sensor,
                                    Rng& rng);

// Eq. 1 and Eq. 2 on given interval measurements (exposed for tests).
IVec3 PositionBox(const Interval& azimuth_rad, const Interval& elevation_rad, const Interval& range_m);
Interval RadiusBox(const Interval& width_rad, const Interval& range_m);

}  // namespace uavsim::core
