// `uavsim export RECORD --csv DIR`: writes every table of a run record as
// DIR/<table>.csv (header row, RFC 4180 quoting, NULL as an empty field).
// `uavsim export RECORD --run-files DIR`: each run's files (record/run_files.hpp).
// `uavsim export RECORD --mcap FILE.mcap [--run ID]`: writes one run as an
// indexed MCAP file of Foxglove messages (record/foxglove_scene.hpp: 3-D
// scene, transforms, event log, one JSON channel per agent), log time =
// simulated time. A record of several runs needs --run.
// Exit: 0 written, 1 a file could not be written, 2 bad input (not a record,
// no or an unknown run id, a run that cannot be read). Nothing is left at
// FILE.mcap unless it was written completely.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace uavsim::cli {

// Adds the subcommand; the returned function runs it if it was selected
// (its exit code) and returns -1 otherwise.
std::function<int()> AddExportCommand(CLI::App& app);

}  // namespace uavsim::cli
