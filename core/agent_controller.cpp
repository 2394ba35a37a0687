#include "core/agent_controller.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "core/avoidance.hpp"
#include "core/control.hpp"
#include "core/dynamics.hpp"
#include "core/free_heading.hpp"
#include "core/guidance.hpp"
#include "core/orca.hpp"
#include "core/resolution.hpp"
#include "core/sensing.hpp"

namespace uavsim::core {
namespace {

// Euclidean norm of a box's half-widths: the radius of a sphere around its
// midpoint that holds the box.
double BoxRadius(const IVec3& b) {
  return std::sqrt(b.x.Radius() * b.x.Radius() + b.y.Radius() * b.y.Radius() + b.z.Radius() * b.z.Radius());
}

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
      process_rng_(Rng::ForStream(MixSeed(seed, kProcessNoiseStream), id)),
      grid_(algorithm.avoidance.resolution == MultiObstacleResolution::kFreeHeading
                ? MakeCandidateGrid(algorithm.avoidance)
                : std::vector<CandidateOffset>{}) {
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
  // The step's lists are members, cleared here, so that their storage is
  // reused from step to step (no heap allocation once they have grown).
  std::vector<const Observed*>& order = order_;
  order.clear();
  for (const Observed& o : others) {
    if (o.state.id == id_) throw std::invalid_argument("AgentController::Step: agent observes itself");
    order.push_back(&o);
  }
  std::sort(order.begin(), order.end(), [](const Observed* a, const Observed* b) { return a->state.id < b->state.id; });

  std::vector<AvoidanceSet>& sets = sets_;
  sets.clear();
  std::vector<std::uint32_t>& seen = seen_;  // ascending: `order` is in id order
  seen.clear();
  const AvoidanceConfig& ac = algorithm_.avoidance;
  const bool orca = ac.mode == AvoidanceMode::kOrca;
  const bool free_heading = !orca && ac.resolution == MultiObstacleResolution::kFreeHeading;
  const bool point = ac.mode == AvoidanceMode::kPoint;
  const bool avoid = ac.mode != AvoidanceMode::kOff;
  std::vector<ConeObstacle>& cones = cones_;
  cones.clear();
  std::vector<OrcaPlane>& planes = planes_;
  planes.clear();
  std::vector<std::size_t>& cone_index = cone_index_;  // decision index of each cone / plane
  cone_index.clear();
  out.decision.obstacles.reserve(order.size());
  const Eigen::Matrix3d body_to_enu = BodyToEnu(own.attitude_rad);  // once for every obstacle
  const Eigen::Vector3d va_mid = me.velocity_enu_mps.Mid();
  // The free-heading cones use the agent's velocity as it steers by it (its
  // speed along its flight direction): the obstacle's absolute velocity is
  // that plus [c], so only [c] widens it.
  const Eigen::Vector3d va_flight = spec_.speed_mps * FlightDirection(own.attitude_rad.y(), own.attitude_rad.z());
  for (const Observed* o : order) {
    if (!o->state.IsActive()) continue;
    const double range = (o->state.position_enu_m - own.position_enu_m).norm();
    if (range > sensor.range_m) continue;
    seen.push_back(o->state.id);
    const ObstacleMeasurement m = MeasureObstacle(own, body_to_enu, o->state, o->radius_m, sensor, rng_);
    auto it = tracks_.find(o->state.id);
    if (it == tracks_.end()) it = tracks_.emplace(o->state.id, VelocityEstimator(algorithm_.estimator, dt_s_)).first;
    const std::optional<IVec3> c = it->second.Update(m.relative_position_m, own_travel_m_, va_flight);

    ObstacleDecision d;
    d.obstacle_id = o->state.id;
    d.tracked = c.has_value();
    if (c && orca) {
      // ORCA on the midpoints: p_B - p_A = S, v_A - v_B = -c.
      const double rb = m.radius_m.IsEmpty() ? o->radius_m : m.radius_m.Mid();
      planes.push_back(OrcaHalfSpace(m.relative_position_m.Mid(), -c->Mid(), va_mid,
                                     spec_.radius_m + ac.safety_factor * rb, ac.orca_horizon_s, dt_s_));
      cone_index.push_back(out.decision.obstacles.size());
    } else if (c && avoid) {
      // The free-heading cones need the classification only (no Eq. 10 correction).
      const AvoidanceResult r = EvaluateObstacle(
          {m.relative_position_m, *c, m.radius_m}, {me.velocity_enu_mps, spec_.radius_m}, algorithm_.avoidance,
          free_heading ? EvaluationScope::kClassification : EvaluationScope::kFull);
      d.threat = r.threat;
      d.conflict = r.conflict;
      d.head_on = r.head_on;
      d.tau_s = r.tau_s;
      d.r_res_m = r.r_res_m;
      if (free_heading) {
        const IVec3 vb = IVec3(va_flight) + *c;
        if (vb.IsBounded() && m.relative_position_m.IsBounded() && !r.r_safe_m.IsEmpty()) {
          ConeObstacle k;
          k.position_m = m.relative_position_m.Mid();
          k.velocity_mps = vb.Mid();
          k.safe_radius_m = point ? r.r_safe_m.Mid() : r.r_safe_m.hi();
          if (ac.responsibility == Responsibility::kReciprocal) {
            const double nb = k.velocity_mps.norm(), na = va_flight.norm();
            k.share = na + nb > 0.0 ? std::clamp(nb / (na + nb), 0.05, 1.0) : 1.0;
          }
          if (!point) {
            k.position_radius_m = BoxRadius(m.relative_position_m);
            k.velocity_radius_mps = BoxRadius(*c);
            if (ac.cone_growth_limit_s > 0.0) k.growth_limit_s = ac.cone_growth_limit_s;
            if (ac.cone_uncertainty == ConeUncertainty::kBox) {
              k.box = true;
              k.position_half_m = Eigen::Vector3d(m.relative_position_m.x.Radius(), m.relative_position_m.y.Radius(),
                                                  m.relative_position_m.z.Radius());
              k.velocity_half_mps = Eigen::Vector3d(c->x.Radius(), c->y.Radius(), c->z.Radius());
            }
          }
          cones.push_back(k);
          cone_index.push_back(out.decision.obstacles.size());
        }
      } else if (r.conflict && (algorithm_.avoidance.unusable_set == UnusableSet::kWholeCircle ||
                                UsableSet(r.avoidance_m, own.attitude_rad.z(), own.attitude_rad.y()))) {
        const Interval inv = Interval(1.0) / Norm(m.relative_position_m);
        sets.push_back({out.decision.obstacles.size(), inv.IsEmpty() ? 0.0 : inv.Mid(), r.avoidance_m});
      }
    }
    out.decision.obstacles.push_back(d);
  }
  // The agent's travel over this step (forward Euler on the state's
  // velocity: constant speed along the attitude), for EstimatorFrame::kOwnMotionRemoved.
  own_travel_m_ += va_flight * dt_s_;
  // An obstacle out of sight loses its track; it is re-acquired from scratch.
  // Both are in ascending id order: one merge pass.
  std::size_t next_seen = 0;
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    while (next_seen < seen.size() && seen[next_seen] < it->first) ++next_seen;
    it = next_seen < seen.size() && seen[next_seen] == it->first ? std::next(it) : tracks_.erase(it);
  }

  Eigen::Vector2d e;  // (pitch, yaw) errors
  const double pitch = own.attitude_rad.y();
  const double yaw = own.attitude_rad.z();
  const Eigen::Vector3d to_target = spec_.waypoints_enu_m[own.waypoint_index] - me.position_enu_m.Mid();
  const Eigen::Vector3d flight = FlightDirection(pitch, yaw);
  const auto steer_to = [&](double yaw_cmd, double path_angle_cmd) {
    e = Eigen::Vector2d(path_angle_cmd - pitch, WrapAngle(yaw_cmd - yaw));
    out.decision.avoiding = true;
  };
  const double pref_yaw = std::atan2(to_target.y(), to_target.x());
  const double pref_el = std::atan2(to_target.z(), Eigen::Vector2d(to_target.x(), to_target.y()).norm());
  if (orca && !planes.empty()) {
    const Eigen::Vector3d pref = spec_.speed_mps * FlightDirection(pref_el, pref_yaw);
    const OrcaSolution sol = SolveOrca(planes, pref, spec_.speed_mps);
    bool binding = false;
    for (std::size_t i = 0; i < planes.size(); ++i) {
      if ((pref - planes[i].point).dot(planes[i].normal) < 0.0) {
        out.decision.obstacles[cone_index[i]].conflict = true;
        out.decision.obstacles[cone_index[i]].used = true;
        binding = true;
      }
    }
    if (binding && sol.velocity_mps.norm() > 1e-6) {
      // The new velocity is the guidance target (constant speed: its direction).
      const Eigen::Vector3d& v = sol.velocity_mps;
      const double el = std::clamp(std::atan2(v.z(), Eigen::Vector2d(v.x(), v.y()).norm()), -ac.max_elevation_rad,
                                   ac.max_elevation_rad);
      steer_to(std::atan2(v.y(), v.x()), el);
    }
  } else if (free_heading && !cones.empty()) {
    const FreeHeadingResult fh =
        ChooseFreeHeading(cones, grid_, va_flight, spec_.speed_mps, pref_yaw, pref_el, ac,
                          {algorithm_.control.max_yaw_accel_radps2, algorithm_.control.max_pitch_accel_radps2});
    out.decision.preferred_blocked = !fh.preferred_free;
    out.decision.all_blocked = fh.blocked;
    out.decision.chosen_margin_m = fh.worst_margin_m;
    if (!fh.preferred_free) {
      steer_to(fh.yaw_rad, fh.path_angle_rad);
      for (std::size_t i : fh.blocking) out.decision.obstacles[cone_index[i]].used = true;
    }
  } else if (const auto res = Resolve(sets, yaw, pitch, algorithm_.avoidance)) {
    e = Eigen::Vector2d(res->elevation_change_rad, res->heading_change_rad);
    out.decision.avoiding = true;
    for (std::size_t idx : res->used) out.decision.obstacles[idx].used = true;
  }
  std::optional<double> capture_rate;
  if (!out.decision.avoiding) {
    const GuidanceError g = WaypointError(to_target, flight);
    e = Eigen::Vector2d(g.elevation_rad, g.heading_rad);
    if (algorithm_.control.capture == WaypointCapture::kTurnCircle) {
      capture_rate = CaptureYawRate(to_target, spec_.speed_mps * flight, algorithm_.control);
    }
  }
  if (!has_prev_error_) {
    prev_error_ = e;  // no derivative kick on the first step
    has_prev_error_ = true;
  }
  Eigen::Vector3d accel = PdCommand(e, prev_error_, algorithm_.control);
  if (capture_rate) {
    const ControlConfig& k = algorithm_.control;
    accel.z() = std::clamp(k.capture_rate_gain_per_s * (*capture_rate - own.rates_radps.z()), -k.max_yaw_accel_radps2,
                           k.max_yaw_accel_radps2);
  }
  prev_error_ = e;
  out.decision.heading_error_rad = e.y();
  out.decision.elevation_error_rad = e.x();
  out.decision.accel_cmd_radps2 = accel;

  out.next = Integrate(own, accel, spec_.speed_mps, dt_s_, algorithm_.control);
  if (algorithm_.process_noise.Enabled()) {
    AddProcessNoise(out.next, spec_.speed_mps, algorithm_.process_noise, process_rng_);  // Eq. 19's w_k
  }
  const Eigen::Vector3d& wp = spec_.waypoints_enu_m[own.waypoint_index];
  if (SegmentPointDistance(own.position_enu_m, out.next.position_enu_m, wp) <= spec_.radius_m + waypoint_tolerance_m_) {
    ++out.next.waypoint_index;
    if (out.next.waypoint_index >= spec_.waypoints_enu_m.size()) out.next.status = AgentStatus::kArrived;
  }
  return out;
}

}  // namespace uavsim::core
