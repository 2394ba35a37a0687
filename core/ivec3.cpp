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
  if (a.IsEmpty()) return Interval::Empty();
  const Interval lo2 = Sqr(Interval(a.x.Mig())) + Sqr(Interval(a.y.Mig())) + Sqr(Interval(a.z.Mig()));
  const Interval hi2 = Sqr(Interval(a.x.Mag())) + Sqr(Interval(a.y.Mag())) + Sqr(Interval(a.z.Mag()));
  return Hull(Sqrt(lo2), Sqrt(hi2));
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
    r[i] = Interval(m(i, 0)) * *c[0] + Interval(m(i, 1)) * *c[1] + Interval(m(i, 2)) * *c[2];
  }
  return {r[0], r[1], r[2]};
}

}  // namespace uavsim::core
