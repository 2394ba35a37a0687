// Obstacle velocity estimation (Eq. 3): both modes enclose the true relative
// velocity, and the set-membership estimate is narrower than the paper's.
#include "core/velocity_estimator.hpp"

#include <gtest/gtest.h>

#include "core/rng.hpp"

namespace uavsim::core {
namespace {

// A position measurement: `p` plus per-axis Gaussian noise of `sigma`,
// clipped to +-`half`, as the box of half-width `half` around it (which
// therefore holds `p`).
IVec3 NoisyBox(Rng& rng, const Eigen::Vector3d& p, double sigma, double half) {
  Eigen::Vector3d meas = p;
  for (int i = 0; i < 3; ++i) meas[i] += std::max(-half, std::min(half, rng.Normal(sigma)));
  return IVec3::Around(meas, half);
}

TEST(VelocityEstimator, PaperDifferenceIsEq3) {
  EstimatorConfig c;
  c.mode = VelocityEstimatorMode::kPaperDifference;
  VelocityEstimator e(c, 0.25);
  EXPECT_FALSE(e.Update(IVec3::Around({100, 0, 0}, 1.0)).has_value());  // first sight
  const auto v = e.Update(IVec3::Around({91, 0, 0}, 1.0));
  ASSERT_TRUE(v.has_value());
  // ([90, 92] - [99, 101]) / 0.25 = [-44, -28]
  EXPECT_DOUBLE_EQ(v->x.lo(), -44.0);
  EXPECT_DOUBLE_EQ(v->x.hi(), -28.0);
}

// Boxes of +-1.5 m around noisy samples of a constant-velocity obstacle.
struct Track {
  Eigen::Vector3d p{200, 50, 0};
  Eigen::Vector3d v{-30, 4, 0};
};

TEST(VelocityEstimator, BothModesEncloseTheTruthAndSetMembershipIsNarrower) {
  for (auto mode : {VelocityEstimatorMode::kPaperDifference, VelocityEstimatorMode::kSetMembership}) {
    EstimatorConfig c;
    c.mode = mode;
    c.observed_accel_factor = 0.0;  // the fixed bound, whose widths are checked below
    VelocityEstimator e(c, 0.25);
    Rng rng(11);
    Track t;
    double width_sum = 0;
    int n = 0;
    for (int k = 0; k < 40; ++k) {
      const auto est = e.Update(NoisyBox(rng, t.p, 0.5, 1.5));
      if (est) {
        EXPECT_TRUE(est->Contains(t.v)) << "mode " << ToString(mode) << " step " << k;
        if (k >= 8) {  // steady state: the full window is available
          width_sum += est->x.Width();
          ++n;
        }
      }
      t.p += t.v * 0.25;
    }
    const double mean_width = width_sum / n;
    if (mode == VelocityEstimatorMode::kPaperDifference) {
      EXPECT_NEAR(mean_width, 24.0, 1e-9);  // (3 + 3) / 0.25: the width warning of ALGORITHM.md §3
    } else {
      // Window m = 4: (3 + 3) / (4 * 0.25) = 6 m/s from the boxes, plus
      // 2 * a dt (m + 1) / 2 = 5 m/s for a = 4 m/s^2; intersections only narrow it.
      EXPECT_LE(mean_width, 11.0 + 1e-9);
      EXPECT_LT(mean_width, 0.5 * 24.0);
    }
  }
}

TEST(VelocityEstimator, IntersectedWindowsStayAnEnclosureAndOnlyNarrow) {
  // EstimatorConfig::max_window_samples: the boxes of windows 1..M
  // intersected. A manoeuvring obstacle (relative acceleration within the
  // bound per axis) measured in boxes of +-1.5 m: the estimate holds the
  // true velocity held over the last step, lies inside the single window's
  // estimate at every step, and is narrower on average.
  EstimatorConfig single;
  EstimatorConfig multi;
  multi.max_window_samples = 10;
  const double dt = 0.25, a = single.rel_accel_bound_mps2;
  for (std::uint64_t seed : {3u, 17u, 29u}) {
    VelocityEstimator e1(single, dt), e2(multi, dt);
    Rng rng(seed);
    Eigen::Vector3d p(150, -40, 10), v(-20, 6, 1);
    double w1 = 0, w2 = 0;
    int n = 0;
    for (int k = 0; k < 120; ++k) {
      const IVec3 box = NoisyBox(rng, p, 0.5, 1.5);
      const auto b1 = e1.Update(box), b2 = e2.Update(box);
      ASSERT_EQ(b1.has_value(), b2.has_value());
      if (b2) {
        EXPECT_TRUE(b2->Contains(v)) << "seed " << seed << " step " << k;
        EXPECT_TRUE(b1->x.Contains(b2->x) && b1->y.Contains(b2->y) && b1->z.Contains(b2->z))
            << "seed " << seed << " step " << k;
        if (k >= 12) {
          w1 += b1->x.Width() + b1->y.Width() + b1->z.Width();
          w2 += b2->x.Width() + b2->y.Width() + b2->z.Width();
          ++n;
        }
      }
      // The velocity held over the next step: changed by at most a dt per axis.
      const Eigen::Vector3d accel(a * std::sin(0.3 * k), a * std::cos(0.17 * k + seed), 0.5 * a * std::sin(0.05 * k));
      v += accel * dt;
      p += v * dt;
    }
    EXPECT_LT(w2, 0.97 * w1) << "seed " << seed;
  }
}

TEST(VelocityEstimator, OwnMotionRemovedBoundsTheObstaclesAccelerationAlone) {
  // The agent turns hard (12 m/s^2 per axis, beyond the 4 m/s^2 bound) while
  // the obstacle flies straight: in the relative frame the bound is broken
  // and the box loses the truth; with the agent's travel added back (and its
  // velocity taken off) the bound holds and so does the enclosure.
  EstimatorConfig relative;
  EstimatorConfig ground;
  ground.frame = EstimatorFrame::kOwnMotionRemoved;
  const double dt = 0.25;
  VelocityEstimator er(relative, dt), eg(ground, dt);
  Rng rng(5);
  Eigen::Vector3d pa(0, 0, 0), va(18, 0, 0), pb(200, 30, 0);
  const Eigen::Vector3d vb(-18, 0, 0);
  Eigen::Vector3d travel = Eigen::Vector3d::Zero();
  Eigen::Vector3d va_prev = va;
  int missed_relative = 0;
  for (int k = 0; k < 60; ++k) {
    const IVec3 box = NoisyBox(rng, pb - pa, 0.5, 1.5);
    const auto br = er.Update(box);
    const auto bg = eg.Update(box, travel, va);
    if (bg) {
      // The relative velocity the agent flies into next (its velocity now).
      EXPECT_TRUE(bg->Contains(vb - va)) << "step " << k;
      if (!br->Contains(vb - va_prev)) ++missed_relative;
    }
    // The agent's velocity held over the step, then a hard turn.
    pa += va * dt;
    travel += va * dt;
    va_prev = va;
    va += Eigen::Vector3d(12.0 * (k % 16 < 8 ? 1 : -1), 12.0 * (k % 12 < 6 ? 1 : -1), 0) * dt;
    pb += vb * dt;
  }
  EXPECT_GT(missed_relative, 0);  // the relative frame's bound was broken: the test is not vacuous
}

TEST(VelocityEstimator, RecoversWhenTheAccelerationBoundIsBroken) {
  EstimatorConfig c;
  c.rel_accel_bound_mps2 = 0.1;
  VelocityEstimator e(c, 0.25);
  Eigen::Vector3d p(0, 0, 0);
  for (int k = 0; k < 10; ++k, p.x() += 5.0) e.Update(IVec3::Around(p, 0.01));
  // Sudden reversal far beyond the bound: the estimate must still exist.
  std::optional<IVec3> est;
  for (int k = 0; k < 10; ++k, p.x() -= 5.0) est = e.Update(IVec3::Around(p, 0.01));
  ASSERT_TRUE(est.has_value());
  EXPECT_FALSE(est->IsEmpty());
  EXPECT_TRUE(est->x.Contains(-20.0));
}

TEST(VelocityEstimator, ObservedAccelerationKeepsATurningNeighbourInTheBox) {
  // EstimatorConfig::observed_accel_factor (issue 12, sixth round): a
  // neighbour looping back to a way-point, 18 m/s at 0.5 rad/s (9 m/s^2
  // across its track, beyond the 4 m/s^2 bound), measured in boxes of
  // +-1 m. With the fixed bound the box misses the velocity held over the
  // last step in most steps of the turn; with the bound raised by the
  // track's own second difference it holds it once two windows exist. On a
  // straight track the boxes stay within 25 % of the fixed bound's widths.
  EstimatorConfig fixed;
  fixed.observed_accel_factor = 0.0;
  EstimatorConfig observed;
  observed.observed_accel_factor = 1.0;
  const double dt = 0.25, w = 0.5, speed = 18.0;
  for (std::uint64_t seed : {2u, 11u, 23u}) {
    VelocityEstimator ef(fixed, dt), eo(observed, dt);
    Rng rng(seed);
    Eigen::Vector3d p(80, 20, 0);
    double heading = 1.0;
    Eigen::Vector3d v_held = speed * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
    int missed_fixed = 0, missed_observed = 0, n = 0;
    for (int k = 0; k < 60; ++k) {
      const IVec3 box = NoisyBox(rng, p, 0.3, 1.0);
      const auto bf = ef.Update(box), bo = eo.Update(box);
      ASSERT_EQ(bf.has_value(), bo.has_value());
      // From the step after the first with two windows (the box propagated
      // from before that was grown by the fixed bound).
      if (bo && k >= 2 * fixed.window_samples + 2) {
        ++n;
        if (!bf->Contains(v_held)) ++missed_fixed;
        if (!bo->Contains(v_held)) ++missed_observed;
      }
      heading += w * dt;
      v_held = speed * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
      p += v_held * dt;
    }
    EXPECT_GT(missed_fixed, n / 2) << "seed " << seed;  // the fixed bound is broken: not vacuous
    EXPECT_EQ(missed_observed, 0) << "seed " << seed;
  }
  // Straight flight: the track shows only noise, the boxes stay narrow.
  VelocityEstimator ef(fixed, dt), eo(observed, dt);
  Rng rng(7);
  Eigen::Vector3d p(150, -40, 10);
  const Eigen::Vector3d v(-20, 6, 1);
  double wf = 0.0, wo = 0.0;
  for (int k = 0; k < 80; ++k) {
    const IVec3 box = NoisyBox(rng, p, 0.3, 1.0);
    const auto bf = ef.Update(box), bo = eo.Update(box);
    if (bo && k >= 10) {
      EXPECT_TRUE(bo->Contains(v)) << "step " << k;
      wf += bf->x.Width() + bf->y.Width() + bf->z.Width();
      wo += bo->x.Width() + bo->y.Width() + bo->z.Width();
    }
    p += v * dt;
  }
  EXPECT_LT(wo, 1.25 * wf);
}

}  // namespace
}  // namespace uavsim::core
