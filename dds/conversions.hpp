// Conversions between the generated wire types (idl/uavsim.idl) and core's
// types. Doubles cross bit for bit (CDR), which the determinism of the
// distributed run relies on. FromWire functions expect a sample that passed
// validation.hpp (finite numbers, enums in range).
#pragma once

#include <cstdint>
#include <vector>

#include "uavsim.h"

#include "core/agent_controller.hpp"
#include "core/run_tracker.hpp"
#include "core/sensed_snapshot.hpp"
#include "core/state.hpp"

namespace uavsim::dds {

wire::State ToWire(const core::AgentState& s, std::uint64_t run_id, std::uint64_t step, double compute_time_s,
                   const core::Decision* decision = nullptr);
core::AgentState FromWire(const wire::State& s);
// The decision a state sample carries (that of the step that led to it).
core::Decision DecisionFromWire(const wire::State& s);

// Hub delivery's sensed snapshot (positions bit for bit).
std::vector<wire::SensedAgent> ToWire(const std::vector<core::SensedAgent>& sensed);
std::vector<core::SensedAgent> FromWire(const std::vector<wire::SensedAgent>& sensed);

wire::Event ToWire(const core::Event& e, std::uint64_t run_id);
core::Event FromWire(const wire::Event& e);

wire::Outcome ToWire(const core::Outcome& o, std::uint64_t run_id, double wall_time_s, std::uint32_t agents_lost);
core::Outcome FromWire(const wire::Outcome& o);

}  // namespace uavsim::dds
