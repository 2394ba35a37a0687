#include "core/avoidance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/resolution.hpp"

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

// Eqs. 4-11 in interval arithmetic (CorrectionForm::kLiteral), with the
// options of docs/PAPER.md. `r` has tau, r_safe and the trigger set.
AvoidanceResult EvaluateLiteral(const IVec3& s, const IVec3& c, const IVec3& va, AvoidanceResult r,
                                const AvoidanceConfig& config, double horizon, EvaluationScope scope) {
  const Interval tau_geom = config.negative_tau == NegativeTau::kClip
                                ? Intersect(r.tau_s, Interval(0.0, horizon))
                                : Intersect(r.tau_s, Interval(-std::numeric_limits<double>::infinity(), horizon));
  if (tau_geom.IsEmpty()) return r;  // the closest approach is past: avoidance complete
  Interval miss_norm;
  if (config.miss_form == MissForm::kCrossProduct) {
    r.miss_m = MissVector(s, c);  // Eq. 4
    // |r_m| = |S x c| / |c| (each box once per factor) is a second enclosure.
    const Interval both = Intersect(Norm(r.miss_m), Norm(Cross(s, c)) / Norm(c));
    miss_norm = both.IsEmpty() ? Norm(r.miss_m) : both;
  } else {
    r.miss_m = s + c * tau_geom;
    miss_norm = Norm(r.miss_m);
  }
  r.r_res_m = r.r_safe_m - miss_norm;  // Eq. 7
  r.conflict = r.threat && r.r_res_m.hi() > 0.0;
  if (!r.conflict) return r;
  const Eigen::Vector3d miss_mid = r.miss_m.Mid();
  r.head_on = miss_mid.norm() < config.head_on_fraction * r.r_safe_m.hi();
  if (scope == EvaluationScope::kClassification) return r;
  const IVec3 vb = va + c;
  const Interval share = Norm(vb) / (Norm(va) + Norm(vb));
  if (r.head_on) {
    r.correction_m = IVec3(share.Mid() * r.r_res_m.hi() * RightOf(va.Mid()));
  } else {
    // Eq. 10: share [r_res] / |[r_m]| (-[r_m]) = share [r_res] (-[r_m]/|[r_m]|),
    // the unit vector enclosed as one function (UnitVector), not as a box
    // over a norm that is independent of it.
    r.correction_m = (share * r.r_res_m) * (-UnitVector(r.miss_m));
  }
  r.avoidance_m = va * tau_geom + r.correction_m;  // Eq. 11
  return r;
}

}  // namespace

Interval TimeToClosestApproach(const IVec3& s, const IVec3& c) { return -Dot(s, c) / SquaredNorm(c); }

IVec3 MissVector(const IVec3& s, const IVec3& c) {
  // c x (S x c) = S (c.c) - c (S.c), written per component so that each
  // square of [c] is enclosed as a square (never negative) and c_x appears
  // once outside them: x: S_x (c_y^2 + c_z^2) - c_x (S_y c_y + S_z c_z).
  // The fraction (c_y^2 + c_z^2) / |c|^2 = a / (a + b), a, b >= 0 and
  // independent, is enclosed exactly by its monotonicity.
  const Interval q[3] = {Sqr(c.x), Sqr(c.y), Sqr(c.z)};
  const Interval* sv[3] = {&s.x, &s.y, &s.z};
  const Interval* cv[3] = {&c.x, &c.y, &c.z};
  const Interval n2 = q[0] + q[1] + q[2];
  // r_m is the projection of S on the plane normal to c, so it lies on the
  // sphere with diameter 0..S (Thales): |r_m - S/2| <= |S|/2 per component.
  const Interval half_norm = Norm(s) * Interval(0.5);
  Interval out[3];
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    const Interval a = q[j] + q[k];  // weight of S_i
    const Interval b = q[i];
    Interval frac = Interval(0.0, 1.0);
    if (a.lo() + b.hi() > 0.0 && a.hi() + b.lo() > 0.0) {
      frac = Intersect(frac, Hull(Interval(a.lo()) / (Interval(a.lo()) + Interval(b.hi())),
                                  Interval(a.hi()) / (Interval(a.hi()) + Interval(b.lo()))));
    }
    const Interval cross_form = *sv[i] * frac - *cv[i] * (*sv[j] * *cv[j] + *sv[k] * *cv[k]) / n2;
    const Interval thales = *sv[i] * Interval(0.5) + Interval(-1.0, 1.0) * half_norm;
    const Interval both = Intersect(cross_form, thales);
    out[i] = both.IsEmpty() ? thales : both;
  }
  return {out[0], out[1], out[2]};
}

IVec3 UnitVector(const IVec3& r) {
  // f = x / sqrt(x^2 + y^2 + z^2) grows with x; for x >= 0 it falls as
  // |y|, |z| grow, for x <= 0 it rises. So its extremes over the box are at
  // x = lo or hi with |y|, |z| at their smallest or largest (mig or mag).
  const Interval* v[3] = {&r.x, &r.y, &r.z};
  Interval out[3];
  for (int i = 0; i < 3; ++i) {
    const Interval& x = *v[i];
    const Interval& y = *v[(i + 1) % 3];
    const Interval& z = *v[(i + 2) % 3];
    const auto f = [](double xv, double yv, double zv) {
      const Interval n2 = Sqr(Interval(xv)) + Sqr(Interval(yv)) + Sqr(Interval(zv));
      return Interval(xv) / Sqrt(n2);
    };
    Interval lo = Interval(-1.0), hi = Interval(1.0);
    if (x.IsBounded() && y.IsBounded() && z.IsBounded()) {
      if (x.lo() != 0.0 || y.Mag() > 0.0 || z.Mag() > 0.0) {
        lo = x.lo() >= 0.0 ? f(x.lo(), y.Mag(), z.Mag()) : f(x.lo(), y.Mig(), z.Mig());
      }
      if (x.hi() != 0.0 || y.Mag() > 0.0 || z.Mag() > 0.0) {
        hi = x.hi() > 0.0 ? f(x.hi(), y.Mig(), z.Mig()) : f(x.hi(), y.Mag(), z.Mag());
      }
    }
    // 0/0 (the box touches the origin on the other axes) leaves [-1, 1].
    const double l = lo.IsEmpty() ? -1.0 : lo.lo();
    const double h = hi.IsEmpty() ? 1.0 : hi.hi();
    out[i] = Interval(std::max(-1.0, l), std::min(1.0, std::max(h, std::max(-1.0, l))));
  }
  return {out[0], out[1], out[2]};
}

bool UsableSet(const IVec3& u, double yaw_rad, double pitch_rad) {
  if (u.IsEmpty() || !u.IsBounded()) return false;
  const AngleBox a = ToAngles(u, yaw_rad, pitch_rad);
  constexpr double kTwoPi = 6.283185307179586476925;
  return !a.heading_rad.IsEmpty() && a.heading_rad.Width() < kTwoPi && a.elevation_rad.IsBounded();
}

AvoidanceResult EvaluateObstacle(const ObstacleInput& obstacle, const OwnInput& own, const AvoidanceConfig& config,
                                 EvaluationScope scope) {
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
  // velocity box touches zero; 0 = no horizon); the paper-literal form keeps
  // negative tau unless negative_tau is kClip.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double horizon = config.tau_horizon_s > 0.0 ? config.tau_horizon_s : kInf;
  const bool literal = config.correction == CorrectionForm::kLiteral && !point;
  if (literal) return EvaluateLiteral(s, c, va, r, config, horizon, scope);
  const Interval tau_geom = Intersect(r.tau_s, Interval(0.0, horizon));
  if (tau_geom.IsEmpty()) return r;
  const bool full = scope == EvaluationScope::kFull;
  // Eq. 10's share of the correction: the agent's part of the pair's change.
  const auto share_of = [&]() {
    const IVec3 vb = va + c;
    return Norm(vb) / (Norm(va) + Norm(vb));
  };

  if (config.correction == CorrectionForm::kConservative && !point) {
    if (full) r.miss_m = s + c * tau_geom;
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
    r.head_on = miss_mid.norm() < config.head_on_fraction * r.r_safe_m.hi();
    if (!full) return r;
    const Eigen::Vector3d away = r.head_on ? RightOf(va.Mid()) : Eigen::Vector3d(-miss_mid.normalized());
    r.correction_m = IVec3(share_of().Mid() * r.r_res_m.hi() * away);
    r.avoidance_m = va * Interval(tau_mid) + r.correction_m;  // Eq. 11 at the midpoint tau
    return r;
  }

  r.miss_m = s + c * tau_geom;
  r.r_res_m = r.r_safe_m - Norm(r.miss_m);
  r.conflict = r.threat && r.r_res_m.hi() > 0.0;
  if (!r.conflict) return r;
  const Eigen::Vector3d miss_mid = r.miss_m.Mid();
  r.head_on = miss_mid.norm() < config.head_on_fraction * r.r_safe_m.hi();
  if (!full) return r;
  const Interval share = share_of();
  if (r.head_on) {
    r.correction_m = IVec3(share.Mid() * r.r_res_m.hi() * RightOf(va.Mid()));
  } else {
    // Eq. 10 on points (the interval forms returned above).
    r.correction_m = IVec3(share.Mid() * r.r_res_m.Mid() * (-miss_mid.normalized()));
  }
  r.avoidance_m = va * tau_geom + r.correction_m;  // Eq. 11
  return r;
}

}  // namespace uavsim::core
