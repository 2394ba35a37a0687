#include "dds/validation.hpp"

#include <cmath>

namespace uavsim::dds {

const char* ToString(Reject r) {
  switch (r) {
    case Reject::kNonFinite: return "non-finite";
    case Reject::kWrongRun: return "wrong-run";
    case Reject::kUnknownAgent: return "unknown-agent";
    case Reject::kStaleStep: return "stale-step";
    case Reject::kFutureStep: return "future-step";
    case Reject::kBadValue: return "bad-value";
    case Reject::kForeignWriter: return "foreign-writer";
    case Reject::kOversized: return "oversized";
  }
  return "?";
}

std::uint64_t RejectCounter::total() const {
  std::uint64_t t = 0;
  for (auto c : counts_) t += c;
  return t;
}

std::string RejectCounter::Summary() const {
  std::string out;
  for (std::size_t i = 0; i < kRejectKinds; ++i) {
    if (counts_[i] == 0) continue;
    if (!out.empty()) out += ", ";
    out += ToString(static_cast<Reject>(i));
    out += " " + std::to_string(counts_[i]);
  }
  return out.empty() ? "none" : out;
}

bool IsFinite(const wire::Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

std::optional<Reject> CheckDecision(const wire::StepDecision& d, std::uint32_t agent_id, std::uint32_t agent_count) {
  if (!std::isfinite(d.heading_error_rad()) || !std::isfinite(d.elevation_error_rad()) ||
      !IsFinite(d.accel_cmd_radps2())) {
    return Reject::kNonFinite;
  }
  if (d.obstacles().size() >= agent_count && !d.obstacles().empty()) return Reject::kBadValue;
  // Interval bounds may be infinite (an unbounded set), never NaN or reversed.
  const auto bad_interval = [](double lo, double hi) { return std::isnan(lo) || std::isnan(hi) || lo > hi; };
  for (const wire::ObstacleDecision& o : d.obstacles()) {
    if (o.obstacle_id() >= agent_count) return Reject::kUnknownAgent;
    if (o.obstacle_id() == agent_id || o.flags() >= (1u << 7)) return Reject::kBadValue;
    if (bad_interval(o.tau_lo_s(), o.tau_hi_s()) || bad_interval(o.r_res_lo_m(), o.r_res_hi_m())) {
      return Reject::kBadValue;
    }
  }
  return std::nullopt;
}

std::optional<Reject> CheckState(const wire::State& s, std::uint64_t run_id, std::uint32_t agent_count,
                                 StepWindow window) {
  if (s.run_id() != run_id) return Reject::kWrongRun;
  if (s.agent_id() >= agent_count) return Reject::kUnknownAgent;
  if (!IsFinite(s.position_enu_m()) || !IsFinite(s.velocity_enu_mps()) || !IsFinite(s.attitude_rad()) ||
      !IsFinite(s.rates_radps()) || !std::isfinite(s.compute_time_s())) {
    return Reject::kNonFinite;
  }
  if (s.status() > 2) return Reject::kBadValue;
  if (auto bad = CheckDecision(s.decision(), s.agent_id(), agent_count)) return bad;
  if (s.step() < window.min_step) return Reject::kStaleStep;
  if (s.step() > window.max_step) return Reject::kFutureStep;
  return std::nullopt;
}

std::optional<Reject> CheckTick(const wire::Tick& t, std::uint64_t run_id, std::uint32_t agent_count) {
  if (t.command() == wire::TICK_SHUTDOWN) return std::nullopt;  // for every run
  if (t.run_id() != run_id) return Reject::kWrongRun;
  if (!std::isfinite(t.time_s())) return Reject::kNonFinite;
  if (t.command() != wire::TICK_STEP && t.command() != wire::TICK_END) return Reject::kBadValue;
  if (t.active().size() > agent_count) return Reject::kOversized;
  for (std::size_t i = 0; i < t.active().size(); ++i) {
    if (t.active()[i] >= agent_count) return Reject::kUnknownAgent;
    if (i > 0 && t.active()[i] <= t.active()[i - 1]) return Reject::kBadValue;
  }
  // Hub delivery: the snapshot lists exactly the active agents, in order.
  if (!t.sensed().empty()) {
    if (t.sensed().size() != t.active().size()) return Reject::kBadValue;
    for (std::size_t i = 0; i < t.sensed().size(); ++i) {
      if (t.sensed()[i].agent_id() != t.active()[i]) return Reject::kBadValue;
      if (!IsFinite(t.sensed()[i].position_enu_m())) return Reject::kNonFinite;
    }
  }
  return std::nullopt;
}

std::optional<Reject> CheckEvent(const wire::Event& e, std::uint64_t run_id, std::uint32_t agent_count) {
  if (e.run_id() != run_id) return Reject::kWrongRun;
  if (!std::isfinite(e.time_s()) || !std::isfinite(e.distance_m())) return Reject::kNonFinite;
  if (e.type() > 4) return Reject::kBadValue;
  if (e.type() != 4 && e.agent_a() >= agent_count) return Reject::kUnknownAgent;
  if (e.type() == 0 && e.agent_b() >= agent_count) return Reject::kUnknownAgent;
  return std::nullopt;
}

std::optional<Reject> CheckOutcome(const wire::Outcome& o) {
  if (!std::isfinite(o.duration_s()) || !std::isfinite(o.wall_time_s())) return Reject::kNonFinite;
  if (o.end_reason() > 3) return Reject::kBadValue;
  for (const auto& p : o.pairs()) {
    if (!std::isfinite(p.min_distance_m()) || !std::isfinite(p.min_clearance_m()) || !std::isfinite(p.time_s())) {
      return Reject::kNonFinite;
    }
  }
  for (const auto& a : o.agents()) {
    if (a.final_status() > 2) return Reject::kBadValue;
    for (double t : a.waypoint_times_s()) {
      if (!std::isfinite(t)) return Reject::kNonFinite;
    }
  }
  return std::nullopt;
}

}  // namespace uavsim::dds
