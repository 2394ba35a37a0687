// Exit codes of the three uavsim processes (uavsim-world, uavsim-agent,
// uavsim-monitor), one table for all: the launcher and the tests read them.
#pragma once

namespace uavsim::dds {

inline constexpr int kExitOk = 0;             // done (collisions are an outcome, not an error)
inline constexpr int kExitError = 1;          // runtime error
inline constexpr int kExitUsage = 2;          // bad arguments, configuration or profiles (nothing started)
inline constexpr int kExitWorldLost = 3;      // agent, monitor: the world went silent or left
inline constexpr int kExitJoinTimeout = 4;    // world: not enough agents/monitors joined in time
inline constexpr int kExitStartFailed = 5;    // world: a run could not start
inline constexpr int kExitInterrupted = 130;  // world: stopped by a signal

}  // namespace uavsim::dds
