// `uavsim montecarlo SCENARIO... --runs N --seed S --modes m1,m2 --in-process`
// Runs N perturbed runs per scenario and mode (run i has seed S + i, the same
// for every mode), on all cores, and prints the Table V quantities.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace uavsim::cli {

// Adds the subcommand; the returned function runs it (exit code).
std::function<int()> AddMonteCarloCommand(CLI::App& app);

}  // namespace uavsim::cli
