// A 3-vector of intervals (an axis-aligned box) and its geometry.
//
// Every function returns an enclosure of the set {f(v) : v in the box(es)}.
// Norm follows the paper: |[v]| = [sqrt(sum mig^2), sqrt(sum mag^2)].
// A box is empty if any component is empty. Units are the caller's.
#pragma once

#include <Eigen/Core>

#include "core/interval.hpp"

namespace uavsim::core {

struct IVec3 {
  Interval x, y, z;

  IVec3() = default;
  IVec3(Interval x_, Interval y_, Interval z_) : x(x_), y(y_), z(z_) {}
  explicit IVec3(const Eigen::Vector3d& p) : x(p.x()), y(p.y()), z(p.z()) {}

  // The box p +- radius on every axis; radius >= 0.
  static IVec3 Around(const Eigen::Vector3d& p, double radius);

  bool IsEmpty() const { return x.IsEmpty() || y.IsEmpty() || z.IsEmpty(); }
  bool IsBounded() const { return x.IsBounded() && y.IsBounded() && z.IsBounded(); }
  bool Contains(const Eigen::Vector3d& p) const { return x.Contains(p.x()) && y.Contains(p.y()) && z.Contains(p.z()); }
  // Component-wise midpoint. Throws std::logic_error on an empty box.
  Eigen::Vector3d Mid() const { return {x.Mid(), y.Mid(), z.Mid()}; }
  // Largest component width.
  double MaxWidth() const;
};

IVec3 operator+(const IVec3& a, const IVec3& b);
IVec3 operator-(const IVec3& a, const IVec3& b);
IVec3 operator-(const IVec3& a);
IVec3 operator*(const IVec3& a, const Interval& s);
IVec3 operator*(const Interval& s, const IVec3& a);
IVec3 operator/(const IVec3& a, const Interval& s);

Interval Dot(const IVec3& a, const IVec3& b);
// Sum of component squares (tighter than Dot(a, a): each square is >= 0).
Interval SquaredNorm(const IVec3& a);
IVec3 Cross(const IVec3& a, const IVec3& b);
// The paper's box magnitude [sqrt(sum mig^2), sqrt(sum mag^2)].
Interval Norm(const IVec3& a);
// a / Norm(a); unbounded components if the box touches the origin.
IVec3 Unit(const IVec3& a);
IVec3 Hull(const IVec3& a, const IVec3& b);
IVec3 Intersect(const IVec3& a, const IVec3& b);
// Product of a point matrix and a box (used for rotations of boxes).
IVec3 Multiply(const Eigen::Matrix3d& m, const IVec3& v);

}  // namespace uavsim::core
