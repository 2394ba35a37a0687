#include "core/avoidance.hpp"

#include <cmath>
#include <limits>

namespace uavsim::core {
namespace {

IVec3 Collapse(const IVec3& v) { return IVec3(v.Mid()); }
Interval Collapse(const Interval& v) { return Interval(v.Mid()); }

bool Triggered(const Interval& tau, ThreatTrigger trigger) {
  switch (trigger) {
    case ThreatTrigger::kSup: return tau.hi() >= 0.0;
    case ThreatTrigger::kMid: return tau.Mid() >= 0.0;
    case ThreatTrigger::kInf: return tau.lo() >= 0.0;
  }
  return false;
}

// The agent's own right in the horizontal plane (rules of the air), from its
// velocity; +x if it flies vertically.
Eigen::Vector3d RightOf(const Eigen::Vector3d& v) {
  const Eigen::Vector3d right(v.y(), -v.x(), 0.0);
  const double n = right.norm();
  return n > 1e-9 ? Eigen::Vector3d(right / n) : Eigen::Vector3d::UnitX();
}

}  // namespace

Interval TimeToClosestApproach(const IVec3& s, const IVec3& c) {
  return -Dot(s, c) / SquaredNorm(c);
}

AvoidanceResult EvaluateObstacle(const ObstacleInput& obstacle, const OwnInput& own,
                                 const AvoidanceConfig& config) {
  const bool point = config.mode == AvoidanceMode::kPoint;
  const IVec3 s = point ? Collapse(obstacle.relative_position_m) : obstacle.relative_position_m;
  const IVec3 c = point ? Collapse(obstacle.relative_velocity_mps) : obstacle.relative_velocity_mps;
  const Interval rb = point ? Collapse(obstacle.radius_m) : obstacle.radius_m;
  const IVec3 va = point ? Collapse(own.velocity_mps) : own.velocity_mps;

  AvoidanceResult r;
  r.tau_s = TimeToClosestApproach(s, c);
  r.r_safe_m = Interval(own.radius_m) + Interval(config.safety_factor) * rb;
  if (r.tau_s.IsEmpty()) return r;  // no relative motion: no closest approach ahead
  r.threat = Triggered(r.tau_s, config.trigger);

  // The geometry uses tau up to the horizon (tau is unbounded when the
  // velocity box touches zero); the paper-literal form keeps negative tau.
  const double horizon = config.tau_horizon_s;
  const Interval tau_geom =
      config.correction == CorrectionForm::kLiteral && !point
          ? Intersect(r.tau_s, Interval(-std::numeric_limits<double>::infinity(), horizon))
          : Intersect(r.tau_s, Interval(0.0, horizon));
  if (tau_geom.IsEmpty()) return r;

  r.miss_m = s + c * tau_geom;
  const IVec3 vb = va + c;
  const Interval share = Norm(vb) / (Norm(va) + Norm(vb));

  if (config.correction == CorrectionForm::kConservative && !point) {
    // |r_m| = |S x c| / |c| has each box once per factor, so its enclosure is
    // far tighter than |S + c tau| (where c appears twice and tau is wide).
    const Interval miss_norm = Norm(Cross(s, c)) / Norm(c);
    r.r_res_m = r.r_safe_m - miss_norm;
    // The direction and the time come from the midpoint geometry; the
    // magnitude is the largest correction any member of the boxes may need.
    const Eigen::Vector3d sm = s.Mid(), cm = c.Mid();
    const double tau_mid = std::min(horizon, -sm.dot(cm) / cm.squaredNorm());
    r.conflict = r.threat && r.r_res_m.hi() > 0.0 && tau_mid > 0.0;
    if (!r.conflict) return r;
    const Eigen::Vector3d miss_mid = sm + cm * tau_mid;
    Eigen::Vector3d away;
    if (miss_mid.norm() < config.head_on_fraction * r.r_safe_m.hi()) {
      away = RightOf(va.Mid());
      r.head_on = true;
    } else {
      away = -miss_mid.normalized();
    }
    r.correction_m = IVec3(share.Mid() * r.r_res_m.hi() * away);
    r.avoidance_m = va * Interval(tau_mid) + r.correction_m;  // Eq. 11 at the midpoint tau
    return r;
  }

  r.r_res_m = r.r_safe_m - Norm(r.miss_m);
  r.conflict = r.threat && r.r_res_m.hi() > 0.0;
  if (!r.conflict) return r;
  const Eigen::Vector3d miss_mid = r.miss_m.Mid();
  const bool head_on = miss_mid.norm() < config.head_on_fraction * r.r_safe_m.hi();
  if (head_on) {
    r.correction_m = IVec3(share.Mid() * r.r_res_m.hi() * RightOf(va.Mid()));
    r.head_on = true;
  } else if (point) {
    // Eq. 10 on points.
    r.correction_m = IVec3(share.Mid() * r.r_res_m.Mid() * (-miss_mid.normalized()));
  } else {
    // Eq. 10 as written, in interval arithmetic.
    r.correction_m = (share * r.r_res_m) * (-Unit(r.miss_m));
  }
  r.avoidance_m = va * tau_geom + r.correction_m;  // Eq. 11
  return r;
}

}  // namespace uavsim::core
