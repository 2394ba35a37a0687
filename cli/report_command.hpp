// `uavsim report RECORD -o DIR [--run ID]`: renders a run record as PNG
// plots and an index.html, by running cli/report/uavsim_report.py with a
// python3 that has matplotlib and numpy.
//
// The script is looked for next to the uavsim binary (the build copies it
// there), in ../share/uavsim/ beside it, then in the source tree. The
// interpreter is $UAVSIM_PYTHON if set, else the first of `python3` on PATH
// and /usr/bin/python3 that imports matplotlib and numpy.
// Exit: 0 written, 1 failure (no python3 with matplotlib, plotting failed),
// 2 bad input (not a record, no such run).
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace uavsim::cli {

// Adds the subcommand; the returned function runs it if it was selected
// (its exit code) and returns -1 otherwise.
std::function<int()> AddReportCommand(CLI::App& app);

}  // namespace uavsim::cli
