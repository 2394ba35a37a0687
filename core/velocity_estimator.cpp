#include "core/velocity_estimator.hpp"

#include <algorithm>
#include <stdexcept>

namespace uavsim::core {

namespace {

// How many boxes the mode keeps: the two of a difference, or the longest
// window's m + 1 (with the observed acceleration, two whole windows: 2 m + 1).
std::size_t KeptSamples(const EstimatorConfig& config) {
  if (config.window_samples < 1) throw std::invalid_argument("VelocityEstimator: window_samples must be >= 1");
  if (config.mode != VelocityEstimatorMode::kSetMembership) return 2;
  const std::size_t window = static_cast<std::size_t>(config.window_samples);
  const std::size_t longest =
      std::max(window, config.max_window_samples > 0 ? static_cast<std::size_t>(config.max_window_samples) : window);
  return config.observed_accel_factor > 0.0 ? std::max(longest + 1, 2 * window + 1) : longest + 1;
}

}  // namespace

VelocityEstimator::VelocityEstimator(const EstimatorConfig& config, double dt_s)
    : config_(config), dt_s_(dt_s), history_(KeptSamples(config)) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("VelocityEstimator: dt_s must be > 0");
}

std::optional<IVec3> VelocityEstimator::Update(const IVec3& s) {
  return Update(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
}

std::optional<IVec3> VelocityEstimator::Update(const IVec3& s, const Eigen::Vector3d& own_travel_m,
                                               const Eigen::Vector3d& own_velocity_mps) {
  const bool ground =
      config_.mode == VelocityEstimatorMode::kSetMembership && config_.frame == EstimatorFrame::kOwnMotionRemoved;
  history_.Push(ground ? s + IVec3(own_travel_m) : s);
  if (config_.mode == VelocityEstimatorMode::kPaperDifference) {
    if (history_.size() < 2) return std::nullopt;
    last_ = (history_.back() - history_.front()) / Interval(dt_s_);
    return last_;
  }
  if (config_.mode == VelocityEstimatorMode::kMidpointDifference) {
    if (history_.size() < 2) return std::nullopt;
    last_ = (history_.back() - IVec3(history_.front().Mid())) / Interval(dt_s_);
    return last_;
  }
  const std::size_t window = static_cast<std::size_t>(config_.window_samples);
  const std::size_t longest =
      std::max(window, config_.max_window_samples > 0 ? static_cast<std::size_t>(config_.max_window_samples) : window);
  if (history_.size() < 2) return std::nullopt;
  // The bound per axis: the configured one, plus (observed_accel_factor > 0)
  // factor x the acceleration the track shows, the second difference of the
  // midpoints over two windows ((S_k - 2 S_{k-m} + S_{k-2m}) / (m dt)^2),
  // once 2 m + 1 samples exist.
  const double a0 = config_.rel_accel_bound_mps2;
  Eigen::Vector3d a(a0, a0, a0);
  if (config_.observed_accel_factor > 0.0 && history_.size() >= 2 * window + 1) {
    const std::size_t n = history_.size();
    const double span = static_cast<double>(window) * dt_s_;
    const Eigen::Vector3d seen =
        (history_[n - 1].Mid() - 2.0 * history_[n - 1 - window].Mid() + history_[n - 1 - 2 * window].Mid()) /
        (span * span);
    a += config_.observed_accel_factor * seen.cwiseAbs();
  }
  // Positions advance with a velocity held over each step, so the difference
  // over m steps is the mean of the m held velocities; the newest one differs
  // from that mean by at most a dt (m + 1) / 2.
  const auto window_box = [&](std::size_t m) {
    const IVec3& newest = history_.back();
    const IVec3& oldest = history_[history_.size() - 1 - m];
    const double span = static_cast<double>(m);
    const IVec3 mean = (newest - oldest) / Interval(span * dt_s_);
    const double k = dt_s_ * (span + 1.0) * 0.5;
    return IVec3{Widen(mean.x, a.x() * k), Widen(mean.y, a.y() * k), Widen(mean.z, a.z() * k)};
  };
  IVec3 estimate = window_box(std::min(window, history_.size() - 1));
  if (longest > window) {
    // Every window's box holds the newest velocity under the same bound, so
    // their intersection does too. If it is empty (the bound was broken),
    // the default window's box is kept alone.
    IVec3 all = estimate;
    for (std::size_t m = 1; m <= longest && m < history_.size(); ++m) {
      if (m != window) all = Intersect(all, window_box(m));
    }
    if (!all.IsEmpty()) estimate = all;
  }
  if (last_) {
    const IVec3 propagated{Widen(last_->x, a.x() * dt_s_), Widen(last_->y, a.y() * dt_s_),
                           Widen(last_->z, a.z() * dt_s_)};
    const IVec3 both = Intersect(estimate, propagated);
    if (!both.IsEmpty()) estimate = both;
  }
  last_ = estimate;
  if (ground) return *last_ - IVec3(own_velocity_mps);  // last_ is the obstacle's own velocity
  return last_;
}

}  // namespace uavsim::core
