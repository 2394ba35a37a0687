// The rounding helpers of core/interval.hpp's inline operators (namespace
// interval_rounding, described below). Header-only; interval.hpp includes it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace uavsim::core {

// Outward rounding without touching the FPU mode. Each bound is computed in
// round-to-nearest; error-free transformations (TwoSum, an fma residual)
// tell whether and in which direction it was rounded, and only then is it
// moved one ulp outward. So exact results stay exact ([1,2] + [3,4] is
// [4,6]) and inexact ones are enclosed.
namespace interval_rounding {

constexpr double kBig = 1e290;    // margin below overflow for the error terms
constexpr double kTiny = 1e-290;  // below this products may lose bits to underflow

inline double NextUp(double x) {
  if (!(x < std::numeric_limits<double>::infinity())) return x;  // +inf, NaN
  if (x == 0.0) return std::numeric_limits<double>::denorm_min();
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  b = x > 0.0 ? b + 1 : b - 1;
  std::memcpy(&x, &b, sizeof b);
  return x;
}
inline double NextDown(double x) { return -NextUp(-x); }

// Sign of (exact - rounded) for r = fl(x + y): -1, 0 or +1; 2 if unknown.
inline int AddError(double x, double y, double r) {
  if (!std::isfinite(r)) return std::isfinite(x) && std::isfinite(y) ? 2 : 0;
  const double yv = r - x;
  const double e = (x - (r - yv)) + (y - yv);  // TwoSum
  return (e > 0.0) - (e < 0.0);
}

// Rounding error e = exact - r of r = fl(x * y), exactly: fma rounds once,
// and x * y - r is representable unless it underflows. std::fma is
// correctly rounded by definition, so hardware and software fma agree bit
// for bit. Returns false if it cannot be told (overflow, underflow range).
inline bool MulErrorValue(double x, double y, double r, double& e) {
  if (x == 0.0 || y == 0.0 || !std::isfinite(x) || !std::isfinite(y)) {
    e = 0.0;
    return true;
  }
  if (!std::isfinite(r) || std::fabs(r) > kBig || std::fabs(r) < kTiny) return false;
  e = std::fma(x, y, -r);
  return true;
}

inline int Sign(double v) { return (v > 0.0) - (v < 0.0); }

// Sign of (exact - rounded) for r = fl(x * y); 2 if it cannot be told.
inline int MulError(double x, double y, double r) {
  double e;
  return MulErrorValue(x, y, r, e) ? Sign(e) : 2;
}

// Sign of (x / y - q) for q = fl(x / y): the remainder x - q y is exact
// (x - p is exact by Sterbenz since p is close to x), its sign over y's.
inline int DivError(double x, double y, double q) {
  if (!std::isfinite(x) || !std::isfinite(y)) return 0;
  if (!std::isfinite(q) || q == 0.0) return x == 0.0 ? 0 : 2;
  const double p = q * y;
  double pe;
  if (!MulErrorValue(q, y, p, pe)) return 2;
  return Sign((x - p) - pe) * Sign(y);
}

// Sign of (sqrt(x) - r) for r = fl(sqrt(x)): the sign of x - r^2.
inline int SqrtError(double x, double r) {
  if (!std::isfinite(r) || r == 0.0) return 0;
  const double p = r * r;
  double pe;
  if (!MulErrorValue(r, r, p, pe)) return 2;
  return Sign((x - p) - pe);
}

// NextUp(x) if `step`, else x, with selects instead of branches: whether a
// bound was rounded, and which way, is data-dependent, and a branch on it
// was mispredicted about every other time (the inline operators' main cost).
inline double NextUpIf(double x, bool step) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  const std::uint64_t positive = x > 0.0;
  std::uint64_t n = b + 2 * positive - 1;  // one ulp up for x > 0, else one ulp down in magnitude
  const std::uint64_t zero = x == 0.0;
  n ^= (n ^ 1) & (0 - zero);                                                      // +-0 -> denorm_min
  const std::uint64_t go = step & (x < std::numeric_limits<double>::infinity());  // +inf, NaN stay
  b ^= (n ^ b) & (0 - go);
  std::memcpy(&x, &b, sizeof b);
  return x;
}

// The bound from r and its error sign (AddError etc.): r where r is already
// on the safe side or exact, else one ulp outward.
inline double Lower(double r, int err) { return -NextUpIf(-r, err == -1 || err == 2); }
inline double Upper(double r, int err) { return NextUpIf(r, err > 0); }

inline double AddDown(double x, double y) {
  const double r = x + y;
  return Lower(r, AddError(x, y, r));
}
inline double AddUp(double x, double y) {
  const double r = x + y;
  return Upper(r, AddError(x, y, r));
}
inline double SubDown(double x, double y) { return AddDown(x, -y); }
inline double SubUp(double x, double y) { return AddUp(x, -y); }
inline double MulDown(double x, double y) {
  const double r = x * y;
  return Lower(r, MulError(x, y, r));
}
inline double MulUp(double x, double y) {
  const double r = x * y;
  return Upper(r, MulError(x, y, r));
}
inline double DivDown(double x, double y) {
  const double q = x / y;
  return Lower(q, DivError(x, y, q));
}
inline double DivUp(double x, double y) {
  const double q = x / y;
  return Upper(q, DivError(x, y, q));
}
inline double SqrtDown(double x) {
  const double r = std::sqrt(x);
  return std::max(0.0, Lower(r, SqrtError(x, r)));
}
inline double SqrtUp(double x) {
  const double r = std::sqrt(x);
  return Upper(r, SqrtError(x, r));
}

}  // namespace interval_rounding

}  // namespace uavsim::core
