// `uavsim check RECORD CHECKS.yaml [--run ID]`: checks the runs of a run
// record against the expectations of a checks file (loader/checks_loader.hpp).
// Default: every run in the record (a Monte-Carlo record is checked as a
// whole); --run ID checks one. Prints one PASS/FAIL line per check with the
// measured value. Exit: 0 all pass, 1 any fails, 2 bad input (checks file,
// not a record, no such run, no runs).
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace uavsim::cli {

// Adds the subcommand; the returned function runs it if it was selected
// (its exit code) and returns -1 otherwise.
std::function<int()> AddCheckCommand(CLI::App& app);

}  // namespace uavsim::cli
