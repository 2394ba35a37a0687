// libFuzzer target: incoming samples at the DDS boundary (issue 7, part 6).
//
// Input: byte 0 picks the type (State, Tick, Event, Outcome or Assign) and
// whether the receiver's run id is the sample's own; byte 1 is the
// receiver's agent count; bytes 2..3 its step window (first step, width);
// the rest is the serialized payload as a reader receives it (CDR with its
// encapsulation header), deserialized with the generated PubSubType exactly
// as Fast DDS does. Then the receiver's validation runs, and an accepted
// sample goes through the conversion to core as the world, agents and
// monitor do.
//
// Properties (a violation aborts): deserialization returns or throws only
// what the middleware catches; a State that CheckState accepts has finite
// numbers, a known agent id, a valid status and a step inside the window; an
// accepted Tick has strictly increasing known ids; an accepted Outcome has
// finite numbers. An Assign's scenario text goes through the loader as the
// agent does (ConfigError is the only failure).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "dds/conversions.hpp"
#include "dds/safe_type.hpp"
#include "dds/validation.hpp"
#include "loader/scenario_loader.hpp"
#include "uavsimPubSubTypes.h"

namespace {

using namespace uavsim;

void Require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz_state_validation: %s\n", what);
  std::abort();
}

bool Finite(const Eigen::Vector3d& v) { return v.allFinite(); }

template <typename PubSub, typename T>
bool Deserialize(const std::uint8_t* data, std::size_t size, T& out) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  dds::SafePubSubType<PubSub> type;  // what dds/endpoints.hpp registers
  return type.deserialize(&payload, &out);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 4) return 0;
  const std::uint8_t kind = data[0] % 5;
  const bool own_run = (data[0] & 0x80) != 0;
  const std::uint32_t agent_count = data[1];
  const dds::StepWindow window{data[2], static_cast<std::uint64_t>(data[2]) + data[3]};
  const std::uint8_t* payload = data + 4;
  const std::size_t payload_size = size - 4;
  constexpr std::uint64_t kRun = 0x5eed5eed5eed5eedULL;

  switch (kind) {
    case 0: {
      wire::State s;
      if (!Deserialize<wire::StatePubSubType>(payload, payload_size, s)) return 0;
      const std::uint64_t run = own_run ? s.run_id() : kRun;
      if (dds::CheckState(s, run, agent_count, window)) return 0;
      Require(s.run_id() == run, "accepted a state of another run");
      Require(s.agent_id() < agent_count, "accepted a state of an unknown agent");
      Require(s.step() >= window.min_step && s.step() <= window.max_step, "accepted a step outside the window");
      Require(s.status() <= 2, "accepted a bad status");
      Require(std::isfinite(s.compute_time_s()), "accepted a non-finite compute time");
      const core::AgentState c = dds::FromWire(s);
      Require(Finite(c.position_enu_m) && Finite(c.velocity_enu_mps) && Finite(c.attitude_rad) && Finite(c.rates_radps),
              "accepted a non-finite state");
      break;
    }
    case 1: {
      wire::Tick t;
      if (!Deserialize<wire::TickPubSubType>(payload, payload_size, t)) return 0;
      const std::uint64_t run = own_run ? t.run_id() : kRun;
      if (dds::CheckTick(t, run, agent_count)) return 0;
      if (t.command() == wire::TICK_SHUTDOWN) return 0;
      Require(std::isfinite(t.time_s()), "accepted a non-finite tick time");
      for (std::size_t i = 0; i < t.active().size(); ++i) {
        Require(t.active()[i] < agent_count, "accepted a tick naming an unknown agent");
        Require(i == 0 || t.active()[i] > t.active()[i - 1], "accepted an unordered active set");
      }
      break;
    }
    case 2: {
      wire::Event e;
      if (!Deserialize<wire::EventPubSubType>(payload, payload_size, e)) return 0;
      const std::uint64_t run = own_run ? e.run_id() : kRun;
      if (dds::CheckEvent(e, run, agent_count)) return 0;
      Require(std::isfinite(e.time_s()) && std::isfinite(e.distance_m()), "accepted a non-finite event");
      (void)dds::FromWire(e);
      break;
    }
    case 3: {
      wire::Outcome o;
      if (!Deserialize<wire::OutcomePubSubType>(payload, payload_size, o)) return 0;
      if (dds::CheckOutcome(o)) return 0;
      Require(std::isfinite(o.duration_s()) && std::isfinite(o.wall_time_s()), "accepted a non-finite outcome");
      (void)dds::FromWire(o);
      break;
    }
    case 4: {
      wire::Assign a;
      if (!Deserialize<wire::AssignPubSubType>(payload, payload_size, a)) return 0;
      try {
        const core::Scenario s = loader::LoadScenarioText(a.scenario_yaml(), "assign");
        Require(!s.agents.empty(), "accepted a scenario without agents");
      } catch (const loader::ConfigError&) {
      }
      break;
    }
  }
  return 0;
}
