// The options every uavsim process (world, agent, monitor) shares, and the
// arguments that forward them to a child process. Transport, discovery and
// security settings belong here, so that the participant is built from one
// struct and `uavsim run` forwards them without knowing each one.
// No Fast DDS here: the launcher links this without the DDS library.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace uavsim::dds {

struct NodeOptions {
  int domain_id = 0;
  std::string profiles;  // XML profiles file ("" = resolve)
  std::string log_level = "info";
  // Multi-host discovery (dds/discovery.hpp), at most one of the two; both
  // empty = the default profile (multicast discovery, UDPv4 only).
  std::string discovery_server;  // HOST[:PORT][,...]: Discovery Server client, UDP only
  std::string peers;             // HOST[:PORT][,...]: initial peers, UDP only
  // DDS-Security (dds/security.hpp): the directory made by
  // scripts/make-security.sh ("" = security off) and the identity in it
  // ("" = the process's role: world, monitor or agent).
  std::string secure_dir;
  std::string identity;
  // Test only: percentage (0..100) of RTPS messages every participant of the
  // run drops on send (Fast DDS's lossy UDPv4 test transport; shared memory
  // and data-sharing off). 0 = the normal transports.
  int loss_percent = 0;
};

// How much longer than on a loss-free network a lost sample may take to be
// repaired at `loss_percent` loss (1 for no loss). A repair needs a
// heartbeat, the reader's ack/nack and the resent data to get through, each
// dropped at that rate, once per 0.1 s heartbeat period: the factor is the
// number of periods after which a sample is still missing with probability
// below 1e-6, relative to the 7 periods of 5 % loss (the defaults hold up to
// 5 %). E.g. 10 %: 1.6, 20 %: 2.9, 30 %: 4.7. The nodes multiply their
// deadlines (agent lost, world lost, start, liveliness lease) by it.
double LossTimeoutScale(int loss_percent);

// Adds the options of NodeOptions that every child of a run shares (all but
// the domain id, the log level and the identity): --profiles, --secure DIR,
// --discovery-server (env UAVSIM_DISCOVERY_SERVER), --peers (env
// UAVSIM_PEERS), --loss-percent. A bad address is a parse error naming the
// entry (the processes exit 2).
void AddSharedNodeOptions(CLI::App& app, NodeOptions& options);

// The command-line arguments that give a child process the shared settings
// of `options` (the inverse of AddSharedNodeOptions).
std::vector<std::string> ForwardedNodeArgs(const NodeOptions& options);

}  // namespace uavsim::dds
