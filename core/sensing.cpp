#include "core/sensing.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace uavsim::core {

Eigen::Matrix3d BodyToEnu(const Eigen::Vector3d& attitude_rad) {
  // Body axes: x forward, y left, z up. Pitch is nose-up positive, hence the
  // rotation about y by -pitch.
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(attitude_rad.z(), Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-attitude_rad.y(), Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(attitude_rad.x(), Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  return r;
}

OwnMeasurement MeasureOwn(const AgentState& own, const SensorConfig& sensor, Rng& rng) {
  OwnMeasurement m;
  const double kp = sensor.confidence_k * sensor.position_sigma_m;
  const double kv = sensor.confidence_k * sensor.airspeed_sigma_mps;
  Eigen::Vector3d p, v;
  for (int i = 0; i < 3; ++i) p[i] = own.position_enu_m[i] + rng.Normal(sensor.position_sigma_m);
  for (int i = 0; i < 3; ++i) v[i] = own.velocity_enu_mps[i] + rng.Normal(sensor.airspeed_sigma_mps);
  m.position_enu_m = IVec3::Around(p, kp);
  m.velocity_enu_mps = IVec3::Around(v, kv);
  return m;
}

IVec3 PositionBox(const Interval& azimuth_rad, const Interval& elevation_rad, const Interval& range_m) {
  const Interval ce = Cos(elevation_rad);
  return {Cos(azimuth_rad) * ce * range_m, Sin(azimuth_rad) * ce * range_m, Sin(elevation_rad) * range_m};
}

Interval RadiusBox(const Interval& width_rad, const Interval& range_m) {
  const Interval s = Sin(width_rad * Interval(0.5));
  return s / (Interval(1.0) - s) * range_m;
}

ObstacleMeasurement MeasureObstacle(const AgentState& own, const AgentState& obstacle, double obstacle_radius_m,
                                    const SensorConfig& sensor, Rng& rng) {
  return MeasureObstacle(own, BodyToEnu(own.attitude_rad), obstacle, obstacle_radius_m, sensor, rng);
}

ObstacleMeasurement MeasureObstacle(const AgentState& own, const Eigen::Matrix3d& body_to_enu,
                                    const AgentState& obstacle, double obstacle_radius_m, const SensorConfig& sensor,
                                    Rng& rng) {
  const Eigen::Vector3d rel_enu = obstacle.position_enu_m - own.position_enu_m;
  const double d = rel_enu.norm();
  if (!(d > 0.0)) {
    throw std::invalid_argument("MeasureObstacle: observer and obstacle centres coincide (agent " +
                                std::to_string(own.id) + ", obstacle " + std::to_string(obstacle.id) + ")");
  }
  const Eigen::Vector3d rel_body = body_to_enu.transpose() * rel_enu;
  const double azimuth = std::atan2(rel_body.y(), rel_body.x());
  const double elevation = std::atan2(rel_body.z(), std::hypot(rel_body.x(), rel_body.y()));
  const double width = 2.0 * std::asin(obstacle_radius_m / (d + obstacle_radius_m));

  const double ka = sensor.confidence_k * sensor.camera_sigma_rad;
  const double kr = sensor.confidence_k * sensor.range_sigma_m;
  const Interval az = Interval::Around(azimuth + rng.Normal(sensor.camera_sigma_rad), ka);
  const Interval el = Interval::Around(elevation + rng.Normal(sensor.camera_sigma_rad), ka);
  const Interval wd = Interval::Around(width + rng.Normal(sensor.camera_sigma_rad), ka);
  const double d_meas = d + rng.Normal(sensor.range_sigma_m);
  // A range is never negative: the lower bound is cut at zero.
  const Interval range = Intersect(Interval::Around(d_meas, kr), Interval(0.0, INFINITY));

  ObstacleMeasurement m;
  m.relative_position_m = Multiply(body_to_enu, PositionBox(az, el, range));
  m.radius_m = RadiusBox(Intersect(wd, Interval(0.0, 3.0)), range);
  m.true_range_m = d;
  return m;
}

}  // namespace uavsim::core
