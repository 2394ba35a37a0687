// Scalar interval arithmetic with guaranteed (outward-rounded) enclosures.
//
// An Interval is a closed set [lo, hi] of reals, possibly unbounded (lo = -inf
// and/or hi = +inf), or the empty set. Arithmetic is carried out by
// Boost.Interval with an outward rounding policy (each bound computed in
// round-to-nearest, then moved one ulp outward), so for every x in X and y
// in Y the exact x op y lies in X op Y. Transcendental functions are evaluated in
// round-to-nearest and then widened outward by two ulps (glibc's sin, cos,
// atan2 are accurate to well under one ulp), and clamped to their true range.
//
// Bad input: constructing [lo, hi] with lo > hi or a NaN bound throws
// std::invalid_argument naming the values. No operation ever yields a NaN
// bound: where IEEE arithmetic would (0 * inf), the result is widened to the
// whole real line, which is still a valid enclosure.
//
// + - * / Sqr Sqrt are inline (below the class): Boost.Interval's case
// analysis with the same rounding, so the same bits as the out-of-line
// Boost formulation kept in namespace `reference` (which the tests compare
// them with). Every target that includes this header gets uavsim_core's
// -ffp-contract=off (core/CMakeLists.txt), so no compiler fuses them.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>

#include "core/interval_rounding.hpp"

namespace uavsim::core {

class Interval {
 public:
  // The degenerate interval [0, 0].
  constexpr Interval() = default;
  // The degenerate interval [v, v]. Throws if v is NaN.
  Interval(double v) : lo_(v), hi_(v) {  // NOLINT(google-explicit-constructor): points are intervals.
    if (std::isnan(v)) ThrowNaNPoint();
  }
  // [lo, hi]. Throws std::invalid_argument if lo > hi or either is NaN.
  Interval(double lo, double hi) : lo_(lo), hi_(hi) {
    if (std::isnan(lo) || std::isnan(hi) || lo > hi) ThrowBadBounds(lo, hi);
  }

  static Interval Empty() { return Interval(kInf_, -kInf_, Unchecked{}); }
  static Interval Entire() { return Interval(-kInf_, kInf_, Unchecked{}); }
  // [mid - radius, mid + radius]; radius must be >= 0.
  static Interval Around(double mid, double radius);  // inline, below the operators

  double lo() const { return lo_; }
  double hi() const { return hi_; }
  bool IsEmpty() const { return lo_ > hi_; }
  bool IsBounded() const { return !IsEmpty() && std::isfinite(lo_) && std::isfinite(hi_); }
  bool Contains(double v) const { return lo_ <= v && v <= hi_; }
  bool Contains(const Interval& other) const;
  // Midpoint; 0 for the whole line, the finite bound +- max for half-lines.
  // Throws std::logic_error on the empty set.
  double Mid() const {
    if (IsEmpty()) ThrowMidOfEmpty();
    if (std::isinf(lo_) || std::isinf(hi_)) return MidUnbounded();
    // hi - lo overflows for bounds of opposite sign near +-max; halving the
    // bounds first cannot overflow (and is only used then, as it can underflow).
    const double m = lo_ + 0.5 * (hi_ - lo_);
    if (std::isfinite(m)) return m;
    return 0.5 * lo_ + 0.5 * hi_;
  }
  double Width() const { return hi_ - lo_; }
  double Radius() const { return 0.5 * Width(); }
  // Smallest and largest absolute value of the members.
  double Mig() const {
    if (IsEmpty()) return kInf_;
    if (lo_ <= 0.0 && hi_ >= 0.0) return 0.0;
    return std::min(std::fabs(lo_), std::fabs(hi_));
  }
  double Mag() const {
    if (IsEmpty()) return 0.0;
    return std::max(std::fabs(lo_), std::fabs(hi_));
  }

  Interval operator-() const {
    if (IsEmpty()) return *this;
    return Interval(-hi_, -lo_, Unchecked{});
  }
  Interval& operator+=(const Interval& o);
  Interval& operator-=(const Interval& o);
  Interval& operator*=(const Interval& o);
  Interval& operator/=(const Interval& o);

  std::string ToString() const;

 private:
  struct Unchecked {};
  Interval(double lo, double hi, Unchecked) : lo_(lo), hi_(hi) {}
  friend Interval MakeUnchecked(double lo, double hi);
  // The result of a rounded operation from its bounds (see the inline operators).
  static Interval FromRounded(double lo, double hi) {
    // Boost's NaN (0 * inf, inf - inf): the whole line; crossed bounds: empty.
    if (std::isnan(lo) || std::isnan(hi)) return Interval(-kInf_, kInf_, Unchecked{});
    if (!(lo <= hi)) return Interval(kInf_, -kInf_, Unchecked{});
    return Interval(lo, hi, Unchecked{});
  }
  friend Interval operator+(const Interval& a, const Interval& b);
  friend Interval operator-(const Interval& a, const Interval& b);
  friend Interval operator*(const Interval& a, const Interval& b);
  friend Interval operator/(const Interval& a, const Interval& b);
  friend Interval Sqr(const Interval& x);
  friend Interval Sqrt(const Interval& x);
  friend Interval Scale(double k, const Interval& x);
  friend Interval Widen(const Interval& x, double radius);
  [[noreturn]] static void ThrowNaNPoint();
  [[noreturn]] static void ThrowBadBounds(double lo, double hi);
  [[noreturn]] static void ThrowMidOfEmpty();
  [[noreturn]] static void ThrowBadRadius(double radius);
  double MidUnbounded() const;
  static constexpr double kInf_ = std::numeric_limits<double>::infinity();

  double lo_ = 0.0;
  double hi_ = 0.0;
};

namespace interval_rounding {
// a / b where b contains zero (and neither is empty or [0, 0]): out of line.
Interval DivideByZeroContaining(const Interval& a, const Interval& b);
}  // namespace interval_rounding

// The operators below follow Boost.Interval's case analysis by signs
// (boost/numeric/interval/arith.hpp, arith2.hpp, detail/division.hpp),
// including the order of its min/max (which decides where a NaN from
// 0 * inf goes before it widens the result to the whole line).
inline Interval operator+(const Interval& a, const Interval& b) {
  namespace r = interval_rounding;
  if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
  return Interval::FromRounded(r::AddDown(a.lo(), b.lo()), r::AddUp(a.hi(), b.hi()));
}

inline Interval operator-(const Interval& a, const Interval& b) {
  namespace r = interval_rounding;
  if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
  return Interval::FromRounded(r::SubDown(a.lo(), b.hi()), r::SubUp(a.hi(), b.lo()));
}

inline Interval operator*(const Interval& a, const Interval& b) {
  namespace r = interval_rounding;
  if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
  // An exact zero times anything (even an unbounded interval) is zero.
  if ((a.lo() == 0.0 && a.hi() == 0.0) || (b.lo() == 0.0 && b.hi() == 0.0)) return Interval(0.0);
  const double xl = a.lo(), xu = a.hi(), yl = b.lo(), yu = b.hi();
  double lo = 0.0, hi = 0.0;  // the Z cases (unreachable after the zero test)
  if (xl < 0.0) {
    if (xu > 0.0) {
      if (yl < 0.0) {
        if (yu > 0.0) {  // M * M
          lo = std::min(r::MulDown(xl, yu), r::MulDown(xu, yl));
          hi = std::max(r::MulUp(xl, yl), r::MulUp(xu, yu));
        } else {  // M * N
          lo = r::MulDown(xu, yl);
          hi = r::MulUp(xl, yl);
        }
      } else if (yu > 0.0) {  // M * P
        lo = r::MulDown(xl, yu);
        hi = r::MulUp(xu, yu);
      }
    } else if (yl < 0.0) {
      if (yu > 0.0) {  // N * M
        lo = r::MulDown(xl, yu);
        hi = r::MulUp(xl, yl);
      } else {  // N * N
        lo = r::MulDown(xu, yu);
        hi = r::MulUp(xl, yl);
      }
    } else if (yu > 0.0) {  // N * P
      lo = r::MulDown(xl, yu);
      hi = r::MulUp(xu, yl);
    }
  } else if (xu > 0.0) {
    if (yl < 0.0) {
      if (yu > 0.0) {  // P * M
        lo = r::MulDown(xu, yl);
        hi = r::MulUp(xu, yu);
      } else {  // P * N
        lo = r::MulDown(xu, yl);
        hi = r::MulUp(xl, yu);
      }
    } else if (yu > 0.0) {  // P * P
      lo = r::MulDown(xl, yl);
      hi = r::MulUp(xu, yu);
    }
  }
  return Interval::FromRounded(lo, hi);
}

// Interval(k) * x for a point k, without the general product's case
// analysis: for a point factor its cases reduce to these (the same bits).
inline Interval Scale(double k, const Interval& x) {
  namespace r = interval_rounding;
  if (std::isnan(k)) return Interval(k) * x;  // as the product: a NaN point is refused
  if (x.IsEmpty()) return Interval::Empty();
  if (k == 0.0 || (x.lo() == 0.0 && x.hi() == 0.0)) return Interval(0.0);
  if (k < 0.0) return Interval::FromRounded(r::MulDown(k, x.hi()), r::MulUp(k, x.lo()));
  return Interval::FromRounded(r::MulDown(k, x.lo()), r::MulUp(k, x.hi()));
}

// x + Interval::Around(0.0, radius), without forming the middle interval
// (the same bits: 0 - radius is what Around's lower bound rounds to).
inline Interval Widen(const Interval& x, double radius) {
  namespace r = interval_rounding;
  if (!(radius >= 0.0)) return x + Interval::Around(0.0, radius);  // Around refuses it
  if (x.IsEmpty()) return Interval::Empty();
  return Interval::FromRounded(r::AddDown(x.lo(), 0.0 - radius), r::AddUp(x.hi(), 0.0 + radius));
}

// Division. If b contains zero the result is the hull of the true quotient
// set: a half-line or the whole line; if b is exactly {0} the quotient set is
// empty and so is the result.
inline Interval operator/(const Interval& a, const Interval& b) {
  namespace r = interval_rounding;
  if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
  if (b.lo() == 0.0 && b.hi() == 0.0) return Interval::Empty();
  if (a.lo() == 0.0 && a.hi() == 0.0) return Interval(0.0);
  const double xl = a.lo(), xu = a.hi(), yl = b.lo(), yu = b.hi();
  if (yl <= 0.0 && yu >= 0.0) return r::DivideByZeroContaining(a, b);
  if (xu < 0.0) {
    if (yu < 0.0) return Interval::FromRounded(r::DivDown(xu, yl), r::DivUp(xl, yu));
    return Interval::FromRounded(r::DivDown(xl, yl), r::DivUp(xu, yu));
  }
  if (xl < 0.0) {
    if (yu < 0.0) return Interval::FromRounded(r::DivDown(xu, yu), r::DivUp(xl, yu));
    return Interval::FromRounded(r::DivDown(xl, yl), r::DivUp(xu, yl));
  }
  if (yu < 0.0) return Interval::FromRounded(r::DivDown(xu, yu), r::DivUp(xl, yl));
  return Interval::FromRounded(r::DivDown(xl, yu), r::DivUp(xu, yl));
}

inline Interval Interval::Around(double mid, double radius) {
  if (!(radius >= 0.0)) ThrowBadRadius(radius);
  return Interval(mid) + Interval(-radius, radius);
}

bool operator==(const Interval& a, const Interval& b);
inline bool operator!=(const Interval& a, const Interval& b) { return !(a == b); }

// The quotient set a / b as up to two disjoint intervals (extended division):
// e.g. [1, 2] / [-1, 1] = (-inf, -1] and [1, +inf).
struct SplitQuotient {
  Interval first;
  std::optional<Interval> second;
};
SplitQuotient DivideSplit(const Interval& a, const Interval& b);

inline Interval Sqr(const Interval& x) {
  namespace r = interval_rounding;
  if (x.IsEmpty()) return x;
  const double xl = x.lo(), xu = x.hi();
  if (xl == xu) {  // a point (or [-0, +0]): both bounds from one product and its error
    const double p = xl * xl;
    const int err = r::MulError(xl, xl, p);
    return Interval::FromRounded(r::Lower(p, err), r::Upper(p, err));
  }
  if (xu < 0.0) return Interval::FromRounded(r::MulDown(xu, xu), r::MulUp(xl, xl));
  if (xl > 0.0) return Interval::FromRounded(r::MulDown(xl, xl), r::MulUp(xu, xu));
  return Interval::FromRounded(0.0, -xl > xu ? r::MulUp(xl, xl) : r::MulUp(xu, xu));
}

// Square root of the non-negative part; empty if x is entirely negative.
inline Interval Sqrt(const Interval& x) {
  namespace r = interval_rounding;
  if (x.IsEmpty() || x.hi() < 0.0) return Interval::Empty();
  const double lo = std::max(0.0, x.lo());
  return Interval::FromRounded(!(lo > 0.0) ? 0.0 : r::SqrtDown(lo), r::SqrtUp(x.hi()));
}
Interval Abs(const Interval& x);
Interval Sin(const Interval& x);
Interval Cos(const Interval& x);
// Enclosure of atan2(y, x) over the box y x x, within [-pi, pi]. If the box
// touches the origin or straddles the branch cut (negative x axis), the
// result is [-pi, pi].
Interval Atan2(const Interval& y, const Interval& x);
// Smallest interval containing both.
Interval Hull(const Interval& a, const Interval& b);
Interval Intersect(const Interval& a, const Interval& b);

// The out-of-line Boost.Interval formulation of the inline operators (as
// before they were inlined), with the same rounding policy: the reference
// the tests hold the inline operators to, bit for bit.
namespace reference {
Interval Add(const Interval& a, const Interval& b);
Interval Sub(const Interval& a, const Interval& b);
Interval Mul(const Interval& a, const Interval& b);
Interval Div(const Interval& a, const Interval& b);
Interval Sqr(const Interval& x);
Interval Sqrt(const Interval& x);
}  // namespace reference

}  // namespace uavsim::core
