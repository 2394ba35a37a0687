#include "core/orca.hpp"

#include <algorithm>
#include <cmath>

namespace uavsim::core {
namespace {

constexpr double kEps = 1e-9;

struct Line {
  Eigen::Vector3d point;
  Eigen::Vector3d direction;  // unit
};

// A unit vector perpendicular to `a` (deterministic).
Eigen::Vector3d AnyPerpendicular(const Eigen::Vector3d& a) {
  const Eigen::Vector3d t = std::fabs(a.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  return a.cross(t).normalized();
}

// Optimum on `line` inside the sphere and the planes [0, count).
bool Lp1(const std::vector<OrcaPlane>& planes, std::size_t count, const Line& line, double radius,
         const Eigen::Vector3d& opt, bool direction_opt, Eigen::Vector3d& result) {
  const double dot = line.point.dot(line.direction);
  const double disc = dot * dot + radius * radius - line.point.squaredNorm();
  if (disc < 0.0) return false;  // the line misses the speed sphere
  const double root = std::sqrt(disc);
  double t_left = -dot - root, t_right = -dot + root;
  for (std::size_t k = 0; k < count; ++k) {
    const double num = (planes[k].point - line.point).dot(planes[k].normal);
    const double den = line.direction.dot(planes[k].normal);
    if (std::fabs(den) < kEps) {
      if (num > kEps) return false;  // parallel and wholly on the wrong side
      continue;
    }
    const double t = num / den;
    if (den > 0.0)
      t_left = std::max(t_left, t);
    else
      t_right = std::min(t_right, t);
    if (t_left > t_right) return false;
  }
  double t;
  if (direction_opt)
    t = opt.dot(line.direction) > 0.0 ? t_right : t_left;
  else
    t = std::clamp((opt - line.point).dot(line.direction), t_left, t_right);
  result = line.point + t * line.direction;
  return true;
}

// Optimum on plane i inside the sphere and the planes [0, i).
bool Lp2(const std::vector<OrcaPlane>& planes, std::size_t i, double radius, const Eigen::Vector3d& opt,
         bool direction_opt, Eigen::Vector3d& result) {
  const OrcaPlane& pi = planes[i];
  const double dist = pi.point.dot(pi.normal);
  const double circle_r2 = radius * radius - dist * dist;
  if (circle_r2 < 0.0) return false;  // the plane misses the speed sphere
  const Eigen::Vector3d centre = dist * pi.normal;
  if (direction_opt) {
    const Eigen::Vector3d d = opt - opt.dot(pi.normal) * pi.normal;
    result = d.squaredNorm() > kEps ? Eigen::Vector3d(centre + std::sqrt(circle_r2) * d.normalized()) : centre;
  } else {
    result = opt + (dist - opt.dot(pi.normal)) * pi.normal;
    if (result.squaredNorm() > radius * radius) {
      const Eigen::Vector3d d = result - centre;
      result = d.squaredNorm() > kEps ? Eigen::Vector3d(centre + std::sqrt(circle_r2) * d.normalized()) : centre;
    }
  }
  for (std::size_t j = 0; j < i; ++j) {
    if ((planes[j].point - result).dot(planes[j].normal) <= 0.0) continue;  // satisfied
    const Eigen::Vector3d cross = pi.normal.cross(planes[j].normal);
    if (cross.squaredNorm() < kEps) return false;  // parallel: plane i wholly invalid
    Line line;
    line.direction = cross.normalized();
    const Eigen::Vector3d in_plane = line.direction.cross(pi.normal);
    line.point =
        pi.point + ((planes[j].point - pi.point).dot(planes[j].normal) / in_plane.dot(planes[j].normal)) * in_plane;
    if (!Lp1(planes, j, line, radius, opt, direction_opt, result)) return false;
  }
  return true;
}

// Returns planes.size() on success, else the index of the plane that failed.
std::size_t Lp3(const std::vector<OrcaPlane>& planes, double radius, const Eigen::Vector3d& opt, bool direction_opt,
                Eigen::Vector3d& result) {
  if (direction_opt)
    result = opt * radius;  // opt is a unit direction here
  else if (opt.squaredNorm() > radius * radius)
    result = opt.normalized() * radius;
  else
    result = opt;
  for (std::size_t i = 0; i < planes.size(); ++i) {
    if ((planes[i].point - result).dot(planes[i].normal) > 0.0) {
      const Eigen::Vector3d keep = result;
      if (!Lp2(planes, i, radius, opt, direction_opt, result)) {
        result = keep;
        return i;
      }
    }
  }
  return planes.size();
}

// The fallback: minimise the largest penetration, from plane `begin` on.
void Lp4(const std::vector<OrcaPlane>& planes, std::size_t begin, double radius, Eigen::Vector3d& result) {
  double distance = 0.0;
  for (std::size_t i = begin; i < planes.size(); ++i) {
    if ((planes[i].point - result).dot(planes[i].normal) <= distance) continue;
    // Planes j < i projected onto plane i: where penetrating i and j equally.
    std::vector<OrcaPlane> projected;
    projected.reserve(i);
    for (std::size_t j = 0; j < i; ++j) {
      OrcaPlane p;
      const Eigen::Vector3d cross = planes[j].normal.cross(planes[i].normal);
      if (cross.squaredNorm() < kEps) {
        if (planes[i].normal.dot(planes[j].normal) > 0.0) continue;  // same direction
        p.point = 0.5 * (planes[i].point + planes[j].point);
      } else {
        const Eigen::Vector3d in_plane = cross.cross(planes[i].normal);
        p.point =
            planes[i].point +
            ((planes[j].point - planes[i].point).dot(planes[j].normal) / in_plane.dot(planes[j].normal)) * in_plane;
      }
      const Eigen::Vector3d n = planes[j].normal - planes[i].normal;
      if (n.squaredNorm() < kEps) continue;
      p.normal = n.normalized();
      projected.push_back(p);
    }
    const Eigen::Vector3d keep = result;
    if (Lp3(projected, radius, planes[i].normal, true, result) < projected.size()) result = keep;
    distance = (planes[i].point - result).dot(planes[i].normal);
  }
}

}  // namespace

OrcaPlane OrcaHalfSpace(const Eigen::Vector3d& relative_position_m, const Eigen::Vector3d& relative_velocity_mps,
                        const Eigen::Vector3d& own_velocity_mps, double combined_radius_m, double horizon_s,
                        double dt_s) {
  const Eigen::Vector3d& p = relative_position_m;
  const Eigen::Vector3d& v = relative_velocity_mps;
  const double r = combined_radius_m;
  const double dist2 = p.squaredNorm();
  Eigen::Vector3d u, n;
  if (dist2 > r * r) {
    const Eigen::Vector3d w = v - p / horizon_s;  // from the cut-off sphere's centre
    const double w2 = w.squaredNorm();
    const double dot1 = w.dot(p);
    if (dot1 < 0.0 && dot1 * dot1 > r * r * w2) {
      // Closest boundary point on the cut-off sphere (centre p/tau, radius r/tau).
      const double wl = std::sqrt(w2);
      n = wl > kEps ? Eigen::Vector3d(w / wl) : Eigen::Vector3d(-p.normalized());
      u = (r / horizon_s - wl) * n;
    } else {
      // Closest boundary point on the cone (apex 0, axis p, sin(half angle) = r/|p|),
      // in the plane of the axis and v.
      const double dist = std::sqrt(dist2);
      const Eigen::Vector3d axis = p / dist;
      Eigen::Vector3d radial = v - v.dot(axis) * axis;
      radial = radial.squaredNorm() > kEps ? Eigen::Vector3d(radial.normalized()) : AnyPerpendicular(axis);
      const double sin_a = r / dist, cos_a = std::sqrt(1.0 - sin_a * sin_a);
      const Eigen::Vector3d leg = cos_a * axis + sin_a * radial;
      n = -sin_a * axis + cos_a * radial;
      u = v.dot(leg) * leg - v;
    }
  } else {
    // Already overlapping: leave the overlap within one step.
    const Eigen::Vector3d w = v - p / dt_s;
    const double wl = w.norm();
    n = wl > kEps ? Eigen::Vector3d(w / wl) : AnyPerpendicular(p.squaredNorm() > kEps ? p : Eigen::Vector3d::UnitX());
    u = (r / dt_s - wl) * n;
  }
  OrcaPlane plane;
  plane.point = own_velocity_mps + 0.5 * u;
  plane.normal = n;
  return plane;
}

OrcaSolution SolveOrca(const std::vector<OrcaPlane>& planes, const Eigen::Vector3d& preferred_mps,
                       double max_speed_mps) {
  OrcaSolution s;
  const std::size_t failed = Lp3(planes, max_speed_mps, preferred_mps, false, s.velocity_mps);
  if (failed < planes.size()) {
    s.feasible = false;
    Lp4(planes, failed, max_speed_mps, s.velocity_mps);
  }
  return s;
}

}  // namespace uavsim::core
