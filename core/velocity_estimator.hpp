// Interval estimate of an obstacle's relative velocity [c] from successive
// relative-position boxes [S_k] (paper Eq. 3, ALGORITHM.md §3).
//
// Paper mode: [c_k] = ([S_k] - [S_{k-1}]) / dt; no estimate on first sight.
// Midpoint mode: [c_k] = ([S_k] - mid[S_{k-1}]) / dt, half as wide; not an
// enclosure of the true velocity (the previous box is taken as its centre).
// Set-membership mode: [c_k] = ([S_k] - [S_{k-m}]) / (m dt), inflated by
// a_max dt (m + 1) / 2 per axis (the newest velocity differs from the
// window's mean velocity by at most that much if |relative acceleration| <=
// a_max per axis), intersected with the previous estimate inflated by
// a_max dt. If the intersection is empty (the bound was broken),
// the window estimate is used alone. Until m samples exist it uses the
// longest window available. With max_window_samples M > m, the boxes of
// every window 1..M (each valid under the same bound, with its own noise
// term 2 rad[S] / (j dt) and acceleration term a_max dt (j + 1) / 2) are
// intersected first; an empty intersection keeps window m's box alone.
// With EstimatorFrame::kOwnMotionRemoved the set-membership windows run on
// [S_k] + D_k, D_k the agent's own travel (the positions of the obstacle in
// a frame fixed to the ground), so the bound a_max is on the obstacle's
// acceleration alone; the result is the obstacle's velocity box minus the
// agent's current velocity. An enclosure while the agent's travel and
// velocity are what it gives (exact in this simulator without process
// noise: constant speed along the known attitude).
// Units: m, s, m/s.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "core/config.hpp"
#include "core/ivec3.hpp"

namespace uavsim::core {

class VelocityEstimator {
 public:
  VelocityEstimator(const EstimatorConfig& config, double dt_s);

  // Adds the position box of this step and returns the velocity box, or
  // nullopt if there is none yet (first sight).
  std::optional<IVec3> Update(const IVec3& relative_position_m);
  // The same with the agent's travel since any fixed instant (own_travel_m)
  // and its velocity now, used by EstimatorFrame::kOwnMotionRemoved only.
  std::optional<IVec3> Update(const IVec3& relative_position_m, const Eigen::Vector3d& own_travel_m,
                              const Eigen::Vector3d& own_velocity_mps);

 private:
  EstimatorConfig config_;
  double dt_s_;
  // The newest boxes, oldest first: a ring of the capacity the mode keeps
  // (adding to a full ring drops the oldest).
  class History {
   public:
    explicit History(std::size_t capacity) : buf_(capacity) {}
    void Push(const IVec3& v) {
      if (size_ < buf_.size()) {
        buf_[Slot(size_++)] = v;
      } else {
        buf_[head_] = v;
        head_ = head_ + 1 == buf_.size() ? 0 : head_ + 1;
      }
    }
    std::size_t size() const { return size_; }
    const IVec3& operator[](std::size_t i) const { return buf_[Slot(i)]; }
    const IVec3& front() const { return (*this)[0]; }
    const IVec3& back() const { return (*this)[size_ - 1]; }

   private:
    std::size_t Slot(std::size_t i) const {
      const std::size_t k = head_ + i;
      return k >= buf_.size() ? k - buf_.size() : k;
    }
    std::vector<IVec3> buf_;
    std::size_t head_ = 0, size_ = 0;
  };
  History history_;
  std::optional<IVec3> last_;
};

}  // namespace uavsim::core
