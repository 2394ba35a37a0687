// RecordReader::ReadDecisions: the decisions and commands tables, joined to
// the steps Steps() read (SCHEMA.md: a row at step k is the agent step k-1 -> k).
#include <algorithm>

#include "record/reader_impl.hpp"
#include "record/record_reader.hpp"

namespace uavsim::record {
namespace {

core::StepRecord* Find(std::vector<core::StepRecord>& steps, std::uint64_t step) {
  auto it = std::lower_bound(steps.begin(), steps.end(), step,
                             [](const core::StepRecord& r, std::uint64_t k) { return r.step < k; });
  return (it != steps.end() && it->step == step) ? &*it : nullptr;
}

// The decision of `agent` in `rec`, sized to the step's agents on first use.
core::Decision* DecisionOf(core::StepRecord* rec, std::int64_t agent) {
  if (rec == nullptr || agent < 0 || static_cast<std::size_t>(agent) >= rec->states.size()) return nullptr;
  if (rec->decisions.size() != rec->states.size()) rec->decisions.assign(rec->states.size(), core::Decision{});
  return &rec->decisions[static_cast<std::size_t>(agent)];
}

core::Interval IntervalOr(const Statement& s, int lo, int hi) {
  if (s.IsNull(lo) || s.IsNull(hi)) return core::Interval::Empty();
  return core::Interval(s.Real(lo), s.Real(hi));
}

}  // namespace

bool RecordReader::ReadDecisions(std::int64_t run_id, std::vector<core::StepRecord>& steps) const {
  bool any = false;
  Statement c(impl_->db,
              "SELECT step, agent, avoiding, heading_error_rad, elevation_error_rad, roll_accel_cmd_radps2, "
              "pitch_accel_cmd_radps2, yaw_accel_cmd_radps2 FROM commands WHERE run_id = ? ORDER BY step, agent");
  c.Bind(1, run_id);
  while (c.Step()) {
    core::Decision* d = DecisionOf(Find(steps, static_cast<std::uint64_t>(c.Int(0))), c.Int(1));
    if (d == nullptr) continue;
    any = true;
    d->avoiding = c.Int(2) != 0;
    d->heading_error_rad = c.Real(3);
    d->elevation_error_rad = c.Real(4);
    d->accel_cmd_radps2 = {c.Real(5), c.Real(6), c.Real(7)};
  }
  Statement s(impl_->db,
              "SELECT step, agent, obstacle, tracked, threat, conflict, head_on, used, tau_lo_s, tau_hi_s, "
              "r_res_lo_m, r_res_hi_m FROM decisions WHERE run_id = ? ORDER BY step, agent, obstacle");
  s.Bind(1, run_id);
  while (s.Step()) {
    core::Decision* d = DecisionOf(Find(steps, static_cast<std::uint64_t>(s.Int(0))), s.Int(1));
    if (d == nullptr) continue;
    any = true;
    core::ObstacleDecision o;
    o.obstacle_id = static_cast<std::uint32_t>(s.Int(2));
    o.tracked = s.Int(3) != 0;
    o.threat = s.Int(4) != 0;
    o.conflict = s.Int(5) != 0;
    o.head_on = s.Int(6) != 0;
    o.used = s.Int(7) != 0;
    o.tau_s = IntervalOr(s, 8, 9);
    o.r_res_m = IntervalOr(s, 10, 11);
    d->obstacles.push_back(o);
  }
  return any;
}

}  // namespace uavsim::record
