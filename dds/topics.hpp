// The typed endpoints of every uavsim topic (see idl/uavsim.idl for fields).
#pragma once

#include "uavsim.h"
#include "uavsimPubSubTypes.h"

#include "dds/endpoints.hpp"

namespace uavsim::dds {

// Agents one world can assign: the assign profile's max_instances (one
// instance per agent) and the bound of Assign::slot_participants.
inline constexpr std::size_t kMaxAssignedAgents = 256;

using JoinWriter = Writer<wire::Join, wire::JoinPubSubType>;
using JoinReader = Reader<wire::Join, wire::JoinPubSubType>;
using AssignWriter = Writer<wire::Assign, wire::AssignPubSubType>;
using AssignReader = Reader<wire::Assign, wire::AssignPubSubType>;
using TickWriter = Writer<wire::Tick, wire::TickPubSubType>;
using TickReader = Reader<wire::Tick, wire::TickPubSubType>;
using StateWriter = Writer<wire::State, wire::StatePubSubType>;
using StateReader = Reader<wire::State, wire::StatePubSubType>;
using EventWriter = Writer<wire::Event, wire::EventPubSubType>;
using EventReader = Reader<wire::Event, wire::EventPubSubType>;
using OutcomeWriter = Writer<wire::Outcome, wire::OutcomePubSubType>;
using OutcomeReader = Reader<wire::Outcome, wire::OutcomePubSubType>;
using StepsWriter = Writer<wire::StepStates, wire::StepStatesPubSubType>;
using StepsReader = Reader<wire::StepStates, wire::StepStatesPubSubType>;

}  // namespace uavsim::dds
