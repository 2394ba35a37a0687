// Multi-host discovery: turns the --discovery-server / --peers settings of
// NodeOptions into the participant's QoS. Each mode has its own participant
// profile in the profiles file (config/dds/uavsim_profiles.xml):
//   uavsim.participant                   default: multicast discovery, UDPv4 only
//   uavsim.participant.discovery_client  Discovery Server client, UDPv4 only
//   uavsim.participant.initial_peers     unicast initial peers, UDPv4 only
// The profile gives the transport and timings; the addresses come from the
// options. Multi-host profiles must not use shared memory: processes that
// share a network namespace but not /dev/shm (containers) would discover
// each other over it and then never exchange data (FASTDDS_NOTES.md).
#pragma once

#include <string>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "dds/dds_error.hpp"
#include "dds/node_options.hpp"

namespace uavsim::dds {

inline constexpr const char* kDiscoveryClientProfile = "uavsim.participant.discovery_client";
inline constexpr const char* kInitialPeersProfile = "uavsim.participant.initial_peers";

// A bad multi-host setting (address that does not parse or resolve, both
// modes at once, a profile that is not UDP only): a configuration error,
// exit code 2 like a bad profile.
class DiscoveryError : public ProfileError {
 public:
  using ProfileError::ProfileError;
};

// The participant profile for `options` (one of the three above).
const char* ParticipantProfileFor(const NodeOptions& options);

// Adds the servers or initial peers of `options` to `qos` (read from
// ParticipantProfileFor(options)) and checks that the profile fits the mode.
// Host names are resolved here (IPv4). Returns a one-line description for
// the log ("" in the default mode). Throws DiscoveryError.
std::string ApplyDiscovery(const NodeOptions& options, int domain_id,
                           eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace uavsim::dds
