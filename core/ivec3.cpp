#include "core/ivec3.hpp"

#include <algorithm>

namespace uavsim::core {

IVec3 IVec3::Around(const Eigen::Vector3d& p, double radius) {
  return {Interval::Around(p.x(), radius), Interval::Around(p.y(), radius), Interval::Around(p.z(), radius)};
}

double IVec3::MaxWidth() const { return std::max({x.Width(), y.Width(), z.Width()}); }

IVec3 operator+(const IVec3& a, const IVec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
IVec3 operator-(const IVec3& a, const IVec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
IVec3 operator-(const IVec3& a) { return {-a.x, -a.y, -a.z}; }
IVec3 operator*(const IVec3& a, const Interval& s) { return {a.x * s, a.y * s, a.z * s}; }
IVec3 operator*(const Interval& s, const IVec3& a) { return a * s; }
IVec3 operator/(const IVec3& a, const Interval& s) { return {a.x / s, a.y / s, a.z / s}; }

Interval Dot(const IVec3& a, const IVec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

Interval SquaredNorm(const IVec3& a) { return Sqr(a.x) + Sqr(a.y) + Sqr(a.z); }

IVec3 Cross(const IVec3& a, const IVec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

Interval Norm(const IVec3& a) {
  namespace r = interval_rounding;
  if (a.IsEmpty()) return Interval::Empty();
  // [sqrt(sum mig^2), sqrt(sum mag^2)] with each bound rounded outward: only
  // the lower sum of the mig squares and the upper sum of the mag squares
  // are formed (mig <= mag, so the other two bounds lie inside).
  const double mx = a.x.Mig(), my = a.y.Mig(), mz = a.z.Mig();
  const double gx = a.x.Mag(), gy = a.y.Mag(), gz = a.z.Mag();
  // Squares below the rounding helpers' underflow range are moved an ulp
  // down even from zero, so there mig^2 may round above mag^2: then both
  // sums, as the hull of their square roots was formed before (the same
  // bits either way).
  constexpr double kSmall = 1e-144;
  if ((gx > 0.0 && gx < kSmall) || (gy > 0.0 && gy < kSmall) || (gz > 0.0 && gz < kSmall)) {
    const Interval lo2 = Sqr(Interval(mx)) + Sqr(Interval(my)) + Sqr(Interval(mz));
    const Interval hi2 = Sqr(Interval(gx)) + Sqr(Interval(gy)) + Sqr(Interval(gz));
    return Hull(Sqrt(lo2), Sqrt(hi2));
  }
  const double lo2 = r::AddDown(r::AddDown(r::MulDown(mx, mx), r::MulDown(my, my)), r::MulDown(mz, mz));
  const double hi2 = r::AddUp(r::AddUp(r::MulUp(gx, gx), r::MulUp(gy, gy)), r::MulUp(gz, gz));
  return Interval(lo2 > 0.0 ? r::SqrtDown(lo2) : 0.0, r::SqrtUp(hi2));
}

IVec3 Unit(const IVec3& a) { return a / Norm(a); }

IVec3 Hull(const IVec3& a, const IVec3& b) { return {Hull(a.x, b.x), Hull(a.y, b.y), Hull(a.z, b.z)}; }

IVec3 Intersect(const IVec3& a, const IVec3& b) {
  return {Intersect(a.x, b.x), Intersect(a.y, b.y), Intersect(a.z, b.z)};
}

IVec3 Multiply(const Eigen::Matrix3d& m, const IVec3& v) {
  const Interval* c[3] = {&v.x, &v.y, &v.z};
  Interval r[3];
  for (int i = 0; i < 3; ++i) {
    r[i] = Scale(m(i, 0), *c[0]) + Scale(m(i, 1), *c[1]) + Scale(m(i, 2), *c[2]);
  }
  return {r[0], r[1], r[2]};
}

}  // namespace uavsim::core
