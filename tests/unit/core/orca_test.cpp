// 3-D ORCA (core/orca.hpp): the truncated velocity obstacle's half-space,
// its reciprocity, the linear program and its infeasible fallback, and a
// closed-loop check that holonomic agents using it do not collide.
#include <cmath>

#include <gtest/gtest.h>

#include "core/orca.hpp"

namespace uavsim::core {
namespace {

// Smallest distance from p of the ray t v, t in [0, tau].
double MinDistanceOnRay(const Eigen::Vector3d& p, const Eigen::Vector3d& v, double tau) {
  const double t = v.squaredNorm() > 0.0 ? std::clamp(p.dot(v) / v.squaredNorm(), 0.0, tau) : 0.0;
  return (p - t * v).norm();
}

TEST(OrcaHalfSpace, HeadOnIsInsideTheVelocityObstacleAndUReachesItsBoundary) {
  const Eigen::Vector3d pa(0, 0, 0), pb(100, 1, 0), va(18, 0, 0), vb(-18, 0, 0);
  const double r = 5.0, tau = 10.0;
  const OrcaPlane h = OrcaHalfSpace(pb - pa, va - vb, va, r, tau, 0.25);
  // v_A itself violates the half-space (it is in the velocity obstacle).
  EXPECT_LT((va - h.point).dot(h.normal), 0.0);
  EXPECT_NEAR(h.normal.norm(), 1.0, 1e-12);
  // v_rel + u is on the boundary: its ray passes at exactly r within tau.
  const Eigen::Vector3d u = 2.0 * (h.point - va);
  EXPECT_NEAR(MinDistanceOnRay(pb - pa, (va - vb) + u, tau), r, 1e-6);
  // The obstacle is slightly left (+y): the normal points right (-y).
  EXPECT_LT(h.normal.y(), 0.0);
}

TEST(OrcaHalfSpace, CutOffSphereForSlowApproach) {
  // Relative velocity small compared with |p| / tau: the closest boundary
  // point is on the cut-off sphere (centre p / tau, radius r / tau).
  const Eigen::Vector3d p(30, 0, 0), vrel(2, 0, 0);
  const OrcaPlane h = OrcaHalfSpace(p, vrel, vrel, 5.0, 10.0, 0.25);
  const Eigen::Vector3d u = 2.0 * (h.point - vrel);
  EXPECT_NEAR(((vrel + u) - p / 10.0).norm(), 0.5, 1e-9);
  EXPECT_NEAR(h.normal.x(), -1.0, 1e-9);
}

TEST(OrcaHalfSpace, SeparatingPairIsUnconstrained) {
  const Eigen::Vector3d va(18, 0, 0), vb(-18, 0, 0);
  const OrcaPlane h = OrcaHalfSpace({-100, 0, 0}, va - vb, va, 5.0, 10.0, 0.25);
  EXPECT_GE((va - h.point).dot(h.normal), 0.0);
}

TEST(OrcaHalfSpace, ReciprocalPlanesAreMirrorImages) {
  const Eigen::Vector3d pa(0, 0, 0), pb(60, 10, 3), va(18, 0, 0), vb(-10, -12, 1);
  const OrcaPlane ha = OrcaHalfSpace(pb - pa, va - vb, va, 5.0, 10.0, 0.25);
  const OrcaPlane hb = OrcaHalfSpace(pa - pb, vb - va, vb, 5.0, 10.0, 0.25);
  EXPECT_NEAR((ha.normal + hb.normal).norm(), 0.0, 1e-9);
  EXPECT_NEAR(((ha.point - va) + (hb.point - vb)).norm(), 0.0, 1e-9);  // u_B = -u_A
}

TEST(OrcaHalfSpace, OverlapPushesApartWithinOneStep) {
  const OrcaPlane h = OrcaHalfSpace({2, 0, 0}, {0, 0, 0}, {0, 0, 0}, 5.0, 10.0, 0.25);
  EXPECT_NEAR(h.normal.x(), -1.0, 1e-9);  // away from B
}

TEST(SolveOrca, PreferredVelocityInsideEveryHalfSpaceIsKept) {
  OrcaPlane p;
  p.point = Eigen::Vector3d(0, 0, 0);
  p.normal = Eigen::Vector3d(0, 1, 0);
  const OrcaSolution s = SolveOrca({p}, {10, 2, 0}, 18.0);
  EXPECT_TRUE(s.feasible);
  EXPECT_NEAR((s.velocity_mps - Eigen::Vector3d(10, 2, 0)).norm(), 0.0, 1e-12);
}

TEST(SolveOrca, ViolatedPlaneProjectsAndTheSpeedSphereHolds) {
  OrcaPlane a, b;
  a.point = Eigen::Vector3d(0, 3, 0);
  a.normal = Eigen::Vector3d(0, 1, 0);  // v.y >= 3
  b.point = Eigen::Vector3d(0, 0, 2);
  b.normal = Eigen::Vector3d(0, 0, 1);  // v.z >= 2
  const OrcaSolution s = SolveOrca({a, b}, {30, 0, 0}, 18.0);
  ASSERT_TRUE(s.feasible);
  EXPECT_NEAR(s.velocity_mps.y(), 3.0, 1e-9);
  EXPECT_NEAR(s.velocity_mps.z(), 2.0, 1e-9);
  EXPECT_NEAR(s.velocity_mps.norm(), 18.0, 1e-9);  // as close to (30,0,0) as |v| <= 18 allows
  EXPECT_GT(s.velocity_mps.x(), 17.0);
}

TEST(SolveOrca, InfeasibleFallsBackToTheLeastPenetration) {
  OrcaPlane a, b;
  a.point = Eigen::Vector3d(5, 0, 0);
  a.normal = Eigen::Vector3d(1, 0, 0);  // v.x >= 5
  b.point = Eigen::Vector3d(-3, 0, 0);
  b.normal = Eigen::Vector3d(-1, 0, 0);  // v.x <= -3
  const OrcaSolution s = SolveOrca({a, b}, {10, 0, 0}, 18.0);
  EXPECT_FALSE(s.feasible);
  // Penetrations 5 - x and x + 3 are equal at x = 1.
  EXPECT_NEAR(s.velocity_mps.x(), 1.0, 1e-9);
  EXPECT_LE(s.velocity_mps.norm(), 18.0 + 1e-9);
}

TEST(SolveOrca, HolonomicAgentsOnARingDoNotCollide) {
  // 8 holonomic agents (|v| <= 18 m/s, 4 Hz) swap sides of a 100 m ring with
  // ORCA between every pair: no pair closer than the combined radius.
  constexpr double kPi = 3.14159265358979323846;
  const int n = 8;
  const double r = 5.0, dt = 0.25;
  std::vector<Eigen::Vector3d> p(n), v(n), goal(n);
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    p[i] = Eigen::Vector3d(100 * std::cos(a), 100 * std::sin(a), 0.1 * i);
    goal[i] = -p[i];
    v[i] = Eigen::Vector3d::Zero();
  }
  double min_d = 1e9;
  for (int step = 0; step < 200; ++step) {
    std::vector<Eigen::Vector3d> nv(n);
    for (int i = 0; i < n; ++i) {
      std::vector<OrcaPlane> planes;
      for (int j = 0; j < n; ++j) {
        if (j != i) planes.push_back(OrcaHalfSpace(p[j] - p[i], v[i] - v[j], v[i], r, 5.0, dt));
      }
      Eigen::Vector3d pref = goal[i] - p[i];
      if (pref.norm() > 18.0) pref = 18.0 * pref.normalized();
      nv[i] = SolveOrca(planes, pref, 18.0).velocity_mps;
    }
    for (int i = 0; i < n; ++i) {
      v[i] = nv[i];
      p[i] += v[i] * dt;
    }
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) min_d = std::min(min_d, (p[i] - p[j]).norm());
  }
  EXPECT_GT(min_d, r - 0.5);  // within the discretisation of the 4 Hz step
  for (int i = 0; i < n; ++i) EXPECT_LT((p[i] - goal[i]).norm(), 10.0) << "agent " << i << " stuck";
}

}  // namespace
}  // namespace uavsim::core
