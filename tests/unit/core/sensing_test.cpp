// Sensor emulation: Eqs. 1 and 2 by hand, and containment of the truth in
// the 3-sigma boxes under Table II noise.
#include "core/sensing.hpp"

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "core/dynamics.hpp"

namespace uavsim::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(PositionBox, Eq1PointMeasurementsGiveTheCartesianPoint) {
  // azimuth 30 deg, elevation 10 deg, range 200 m.
  const double az = kPi / 6, el = kPi / 18, d = 200.0;
  const IVec3 s = PositionBox(Interval(az), Interval(el), Interval(d));
  const Eigen::Vector3d expected(d * std::cos(az) * std::cos(el), d * std::sin(az) * std::cos(el), d * std::sin(el));
  EXPECT_TRUE(s.Contains(expected));
  EXPECT_LT(s.MaxWidth(), 1e-10);
  EXPECT_NEAR(s.x.Mid(), 170.57371, 1e-4);  // 200 cos30 cos10
  EXPECT_NEAR(s.y.Mid(), 98.48078, 1e-4);   // 200 sin30 cos10
  EXPECT_NEAR(s.z.Mid(), 34.72964, 1e-4);   // 200 sin10
}

TEST(PositionBox, Eq1IntervalAroundZeroAzimuthKeepsTheCosineMaximum) {
  const IVec3 s = PositionBox(Interval(-0.01, 0.01), Interval(0.0), Interval(99.0, 101.0));
  EXPECT_DOUBLE_EQ(s.x.hi(), 101.0);  // cos(0) = 1 is inside the azimuth interval
  EXPECT_LE(s.x.lo(), 99.0 * std::cos(0.01));
  EXPECT_NEAR(s.y.hi(), 101.0 * std::sin(0.01), 1e-9);
}

TEST(RadiusBox, Eq2InvertsTheAngularWidth) {
  const double r = 2.5, d = 100.0;
  const double alpha = 2.0 * std::asin(r / (d + r));
  const Interval rb = RadiusBox(Interval(alpha), Interval(d));
  EXPECT_TRUE(rb.Contains(r));
  EXPECT_LT(rb.Width(), 1e-9);
  // Table II widths: +-3 sigma on alpha and +-1.5 m on d at 100 m.
  const Interval wide = RadiusBox(Interval::Around(alpha, 3 * 5.208e-5), Interval::Around(d, 1.5));
  EXPECT_TRUE(wide.Contains(r));
  // r scales with d (+-1.5 %) and with sin(alpha/2) (+-0.32 % from +-1.56e-4
  // rad on alpha = 0.0488 rad): about [2.4544, 2.5458].
  EXPECT_NEAR(wide.lo(), 2.4544, 0.001);
  EXPECT_NEAR(wide.hi(), 2.5458, 0.001);
}

TEST(BodyToEnu, BodyXAxisIsTheFlightDirection) {
  const Eigen::Vector3d att(0.0, 0.3, 1.2);
  const Eigen::Vector3d x = BodyToEnu(att) * Eigen::Vector3d::UnitX();
  EXPECT_NEAR((x - FlightDirection(0.3, 1.2)).norm(), 0.0, 1e-12);
}

AgentState At(Eigen::Vector3d p, double yaw) {
  AgentState s;
  s.position_enu_m = p;
  s.attitude_rad = Eigen::Vector3d(0, 0, yaw);
  s.velocity_enu_mps = 18.0 * FlightDirection(0, yaw);
  return s;
}

TEST(MeasureObstacle, ZeroNoiseBoxIsTheTrueRelativePositionInEnuAxes) {
  SensorConfig sensor;
  sensor.camera_sigma_rad = 0;
  sensor.range_sigma_m = 0;
  Rng rng(1);
  const AgentState own = At({10, 20, 0}, kPi / 2);  // flying north
  AgentState other = At({40, 120, 5}, -kPi / 2);
  other.id = 1;
  const ObstacleMeasurement m = MeasureObstacle(own, other, 2.5, sensor, rng);
  EXPECT_TRUE(m.relative_position_m.Contains(Eigen::Vector3d(30, 100, 5)));
  EXPECT_LT(m.relative_position_m.MaxWidth(), 1e-9);
  EXPECT_NEAR(m.radius_m.Mid(), 2.5, 1e-9);
}

TEST(MeasureObstacle, TruthLiesInTheThreeSigmaBoxesAtTheExpectedRate) {
  SensorConfig sensor;  // Table II
  Rng rng(7);
  const AgentState own = At({0, 0, 0}, 0.4);
  AgentState other = At({150, 60, -10}, 2.0);
  other.id = 1;
  const Eigen::Vector3d truth = other.position_enu_m - own.position_enu_m;
  int inside = 0, radius_inside = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const ObstacleMeasurement m = MeasureObstacle(own, other, 2.5, sensor, rng);
    inside += m.relative_position_m.Contains(truth);
    radius_inside += m.radius_m.Contains(2.5);
  }
  // Each of the 4 measurements is inside its +-3 sigma with p = 0.9973, so
  // all four with p >= 0.989; the radius needs 2 of them (>= 0.9946).
  EXPECT_GT(inside, 0.985 * n);
  EXPECT_GT(radius_inside, 0.99 * n);
  EXPECT_LT(radius_inside, n + 1);
}

// The overload that takes the observer's rotation (computed once per step)
// gives the same boxes bit for bit, and draws the same noise.
TEST(MeasureObstacle, GivenRotationGivesTheSameBitsAndNoise) {
  SensorConfig sensor;  // Table II
  Rng a(11), b(11), pick(12);
  for (int i = 0; i < 500; ++i) {
    AgentState own = At({pick.Uniform() * 100, pick.Uniform() * 100, pick.Uniform() * 10}, pick.Uniform() * 6 - 3);
    own.attitude_rad = Eigen::Vector3d(pick.Uniform() - 0.5, pick.Uniform() - 0.5, pick.Uniform() * 6 - 3);
    AgentState other = At({200 * pick.Uniform() - 100, 200 * pick.Uniform() - 100, 20 * pick.Uniform()}, 1.0);
    other.id = 1;
    const ObstacleMeasurement m1 = MeasureObstacle(own, other, 2.5, sensor, a);
    const ObstacleMeasurement m2 = MeasureObstacle(own, BodyToEnu(own.attitude_rad), other, 2.5, sensor, b);
    const Interval* x1[4] = {&m1.relative_position_m.x, &m1.relative_position_m.y, &m1.relative_position_m.z,
                             &m1.radius_m};
    const Interval* x2[4] = {&m2.relative_position_m.x, &m2.relative_position_m.y, &m2.relative_position_m.z,
                             &m2.radius_m};
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(std::memcmp(x1[k], x2[k], sizeof(Interval)), 0) << i << " " << k;
    }
    EXPECT_EQ(m1.true_range_m, m2.true_range_m);
  }
  EXPECT_EQ(a.NextU64(), b.NextU64());  // the same number of draws
}

TEST(MeasureOwn, BoxesAreTruthPlusNoisePlusMinusThreeSigma) {
  SensorConfig sensor;
  Rng rng(3);
  const AgentState own = At({1, 2, 3}, 0.0);
  const OwnMeasurement m = MeasureOwn(own, sensor, rng);
  EXPECT_NEAR(m.position_enu_m.x.Width(), 6 * 0.5, 1e-9);
  EXPECT_NEAR(m.velocity_enu_mps.y.Width(), 6 * 0.5, 1e-9);
  int inside = 0;
  for (int i = 0; i < 10000; ++i)
    inside += MeasureOwn(own, sensor, rng).velocity_enu_mps.Contains(own.velocity_enu_mps);
  EXPECT_GT(inside, 9850);
}

}  // namespace
}  // namespace uavsim::core
