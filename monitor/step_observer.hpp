// What the monitor hands out as it records: a narrow observer of the
// assembled steps, for a live view or any other consumer that wants a
// distributed run as it happens, without DDS and without reading the record.
//
// Calls come on the monitor's main thread, in order per run: OnRunBegin, then
// OnStep for every assembled step in step order (a continued run starts
// after the last step its predecessor recorded) and OnEvent for every event
// the world published, interleaved as they arrive (an event of step k may
// come before or after step k+1 is assembled), then OnRunEnd once the
// outcome is recorded. A step held back by a missing state sample is handed
// out once it is complete, or when the monitor gives the missing ones up at
// the end (OnGap). Implementations must return quickly (copy what they need,
// hand it to their own thread) and must not throw.
#pragma once

#include <cstdint>
#include <vector>

#include "core/run_tracker.hpp"
#include "core/scenario.hpp"
#include "core/step_assembler.hpp"
#include "monitor/run_info.hpp"

namespace uavsim::monitor {

class StepObserver {
 public:
  virtual ~StepObserver() = default;
  // The run was assigned (its scenario is known) and its record begun or continued.
  virtual void OnRunBegin(const RunInfo& /*info*/, const core::Scenario& /*scenario*/) {}
  // Step `step.record.step` of `run_id`: every agent's state, decisions,
  // compute times and the separations of the active pairs.
  virtual void OnStep(std::uint64_t /*run_id*/, const core::StepAssembler::Step& /*step*/) {}
  // An event of the run (collision, way-point, arrived, lost, run_ended).
  virtual void OnEvent(std::uint64_t /*run_id*/, const core::Event& /*event*/) {}
  // Steps from..to (inclusive) will not come.
  virtual void OnGap(std::uint64_t /*run_id*/, const core::StepAssembler::Gap& /*gap*/) {}
  // The outcome is recorded; nothing more comes for the run.
  virtual void OnRunEnd(std::uint64_t /*run_id*/, const RunSummary& /*summary*/) {}
};

}  // namespace uavsim::monitor
