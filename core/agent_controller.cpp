#include "core/agent_controller.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "core/avoidance.hpp"
#include "core/control.hpp"
#include "core/dynamics.hpp"
#include "core/guidance.hpp"
#include "core/resolution.hpp"
#include "core/sensing.hpp"

namespace uavsim::core {
namespace {

// Distance from point p to the segment a -> b.
double SegmentPointDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& p) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * ab - p).norm();
}

}  // namespace

AgentController::AgentController(std::uint32_t id, AgentSpec spec, AlgorithmConfig algorithm, double dt_s,
                                 double waypoint_tolerance_m, std::uint64_t seed)
    : id_(id),
      spec_(std::move(spec)),
      algorithm_(algorithm),
      dt_s_(dt_s),
      waypoint_tolerance_m_(waypoint_tolerance_m),
      rng_(Rng::ForStream(seed, id)),
      process_rng_(Rng::ForStream(MixSeed(seed, kProcessNoiseStream), id)) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("AgentController: dt_s must be > 0");
  if (spec_.waypoints_enu_m.empty()) throw std::invalid_argument("AgentController: agent has no way-points");
}

StepOutput AgentController::Step(const AgentState& own, const std::vector<Observed>& others) {
  if (own.id != id_) {
    throw std::invalid_argument("AgentController::Step: state of agent " + std::to_string(own.id) +
                                " given to controller " + std::to_string(id_));
  }
  if (!own.IsActive()) throw std::invalid_argument("AgentController::Step: agent is not active");
  if (own.waypoint_index >= spec_.waypoints_enu_m.size()) {
    throw std::invalid_argument("AgentController::Step: way-point index out of range");
  }

  StepOutput out;
  const SensorConfig& sensor = algorithm_.sensor;
  const OwnMeasurement me = MeasureOwn(own, sensor, rng_);

  // Observe in id order so the noise sequence does not depend on the order
  // the states arrived in.
  std::vector<const Observed*> order;
  order.reserve(others.size());
  for (const Observed& o : others) {
    if (o.state.id == id_) throw std::invalid_argument("AgentController::Step: agent observes itself");
    order.push_back(&o);
  }
  std::sort(order.begin(), order.end(), [](const Observed* a, const Observed* b) { return a->state.id < b->state.id; });

  std::vector<AvoidanceSet> sets;
  std::set<std::uint32_t> seen;
  const bool avoid = algorithm_.avoidance.mode != AvoidanceMode::kOff;
  for (const Observed* o : order) {
    if (!o->state.IsActive()) continue;
    const double range = (o->state.position_enu_m - own.position_enu_m).norm();
    if (range > sensor.range_m) continue;
    seen.insert(o->state.id);
    const ObstacleMeasurement m = MeasureObstacle(own, o->state, o->radius_m, sensor, rng_);
    auto it = tracks_.find(o->state.id);
    if (it == tracks_.end()) it = tracks_.emplace(o->state.id, VelocityEstimator(algorithm_.estimator, dt_s_)).first;
    const std::optional<IVec3> c = it->second.Update(m.relative_position_m);

    ObstacleDecision d;
    d.obstacle_id = o->state.id;
    d.tracked = c.has_value();
    if (c && avoid) {
      const AvoidanceResult r =
          EvaluateObstacle({m.relative_position_m, *c, m.radius_m}, {me.velocity_enu_mps, spec_.radius_m},
                           algorithm_.avoidance);
      d.threat = r.threat;
      d.conflict = r.conflict;
      d.head_on = r.head_on;
      d.tau_s = r.tau_s;
      d.r_res_m = r.r_res_m;
      const bool usable = algorithm_.avoidance.unusable_set == UnusableSet::kWholeCircle ||
                          UsableSet(r.avoidance_m, own.attitude_rad.z(), own.attitude_rad.y());
      if (r.conflict && usable) {
        const Interval inv = Interval(1.0) / Norm(m.relative_position_m);
        sets.push_back({out.decision.obstacles.size(), inv.IsEmpty() ? 0.0 : inv.Mid(), r.avoidance_m});
      }
    }
    out.decision.obstacles.push_back(d);
  }
  // An obstacle out of sight loses its track; it is re-acquired from scratch.
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    it = seen.count(it->first) ? std::next(it) : tracks_.erase(it);
  }

  Eigen::Vector2d e;  // (pitch, yaw) errors
  const double pitch = own.attitude_rad.y();
  const double yaw = own.attitude_rad.z();
  if (const auto res = Resolve(sets, yaw, pitch, algorithm_.avoidance)) {
    e = Eigen::Vector2d(res->elevation_change_rad, res->heading_change_rad);
    out.decision.avoiding = true;
    for (std::size_t idx : res->used) out.decision.obstacles[idx].used = true;
  } else {
    const Eigen::Vector3d to_target = spec_.waypoints_enu_m[own.waypoint_index] - me.position_enu_m.Mid();
    const GuidanceError g = WaypointError(to_target, FlightDirection(pitch, yaw));
    e = Eigen::Vector2d(g.elevation_rad, g.heading_rad);
  }
  if (!has_prev_error_) {
    prev_error_ = e;  // no derivative kick on the first step
    has_prev_error_ = true;
  }
  const Eigen::Vector3d accel = PdCommand(e, prev_error_, algorithm_.control);
  prev_error_ = e;
  out.decision.heading_error_rad = e.y();
  out.decision.elevation_error_rad = e.x();
  out.decision.accel_cmd_radps2 = accel;

  out.next = Integrate(own, accel, spec_.speed_mps, dt_s_, algorithm_.control);
  if (algorithm_.process_noise.Enabled()) {
    AddProcessNoise(out.next, spec_.speed_mps, algorithm_.process_noise, process_rng_);  // Eq. 19's w_k
  }
  const Eigen::Vector3d& wp = spec_.waypoints_enu_m[own.waypoint_index];
  if (SegmentPointDistance(own.position_enu_m, out.next.position_enu_m, wp) <=
      spec_.radius_m + waypoint_tolerance_m_) {
    ++out.next.waypoint_index;
    if (out.next.waypoint_index >= spec_.waypoints_enu_m.size()) out.next.status = AgentStatus::kArrived;
  }
  return out;
}

}  // namespace uavsim::core
