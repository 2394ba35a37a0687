// uavsim: the command-line front end. Subcommands:
//   run SCENARIO [--in-process] [--seed N]   run one scenario
//   validate SCENARIO...                     check scenario files
//   run [--in-process] SCENARIO --record FILE.db   also write the run record
//   check RECORD CHECKS.yaml | report RECORD -o DIR | export RECORD --csv DIR
// Exit codes: 0 success, 1 run failure, 2 bad input or usage.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/check_command.hpp"
#include "cli/export_command.hpp"
#include "cli/montecarlo_command.hpp"
#include "cli/report_command.hpp"
#include "cli/run_recorder.hpp"
#include "cli/summary.hpp"
#include "core/simulator.hpp"
#include "loader/scenario_loader.hpp"
#ifdef UAVSIM_WITH_DDS
#include "cli/launch.hpp"
#endif

namespace {

using namespace uavsim;

int RunInProcessCommand(const std::string& path, std::optional<std::uint64_t> seed_opt, bool perturb,
                        const std::string& record_path) {
  const core::Scenario scenario = loader::LoadScenarioFile(path);
  const std::uint64_t seed = seed_opt.value_or(scenario.default_seed);
  core::RunOptions options;
  options.keep_states = false;
  options.perturb = perturb;
  std::optional<cli::RunRecorder> recorder;  // streams every step into the record
  if (!record_path.empty()) recorder.emplace(record_path, scenario, seed, options);
  const auto start = std::chrono::steady_clock::now();
  const core::RunResult result = core::RunInProcess(scenario, seed, options, recorder ? recorder->OnStep() : nullptr);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (recorder) recorder->Finish(result);
  std::cout << cli::FormatInProcessOutcome(scenario, result.outcome, wall_s);
  return 0;
}

int ValidateCommand(const std::vector<std::string>& paths) {
  int rc = 0;
  for (const std::string& p : paths) {
    try {
      const core::Scenario s = loader::LoadScenarioFile(p);
      std::cout << p << ": ok (" << s.name << ", " << s.agents.size() << " agents)\n";
    } catch (const loader::ConfigError& e) {
      std::cerr << e.what() << "\n";
      rc = 2;
    }
  }
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"uavsim: distributed multi-agent UAV simulator with interval collision avoidance"};
  app.require_subcommand(1);
  // Misuse (unknown option, missing argument, bad value) prints the error and
  // the usage of the (sub)command, and exits 2.
  app.failure_message(CLI::FailureMessage::help);
  app.set_version_flag("--version", std::string(UAVSIM_VERSION) + " (" + UAVSIM_GIT_REVISION + ")");

  CLI::App* run = app.add_subcommand("run", "Run one scenario (distributed processes by default)");
  std::string run_path;
  bool in_process = false;
  std::optional<std::uint64_t> seed;
  // No CLI::ExistingFile: the loader reports a missing or unreadable file in
  // the shape of every other configuration error (file:1:1: ...).
  run->add_option("scenario", run_path, "Scenario YAML file")->required();
  run->add_flag("--in-process", in_process, "Run every agent in this process (the reference simulator)");
  bool perturb = false;
  run->add_flag("--perturb", perturb, "Perturb the initial states from the seed, as Monte-Carlo run 'seed' does");
  std::string record_path;
  run->add_option("--record", record_path, "Also write the run into this run record (SQLite; created or appended to)");
#ifdef UAVSIM_WITH_DDS
  cli::RunDistributedArgs dds_args;
  cli::AddRunDistributedOptions(*run, dds_args);
#else
  run->add_option("--seed", seed, "Run seed (default: the scenario's seed)")->check(CLI::NonNegativeNumber);
#endif

  const std::function<int()> montecarlo = cli::AddMonteCarloCommand(app);
  const std::function<int()> check = cli::AddCheckCommand(app);
  const std::function<int()> report = cli::AddReportCommand(app);
  const std::function<int()> export_record = cli::AddExportCommand(app);

  CLI::App* validate = app.add_subcommand("validate", "Check scenario files and report every error");
  std::vector<std::string> validate_paths;
  validate->add_option("scenarios", validate_paths, "Scenario YAML files")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }

  try {
    if (*run) {
#ifdef UAVSIM_WITH_DDS
      if (!in_process) {
        dds_args.perturb = perturb;
        dds_args.scenario_path = run_path;
        dds_args.record_path = record_path;  // the monitor writes the run record
        return cli::RunDistributed(dds_args);
      }
      if (dds_args.live_port) {
        std::cerr << "uavsim run: --live is served by the monitor of a distributed run (drop --in-process)\n";
        return 2;
      }
      seed = dds_args.seed;
#endif
      return RunInProcessCommand(run_path, seed, perturb, record_path);
    }
    if (*validate) return ValidateCommand(validate_paths);
    if (const int rc = montecarlo(); rc >= 0) return rc;
    if (const int rc = check(); rc >= 0) return rc;
    if (const int rc = report(); rc >= 0) return rc;
    if (const int rc = export_record(); rc >= 0) return rc;
  } catch (const loader::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const record::RecordError& e) {  // e.g. --record names a file that is not a run record
    std::cerr << "uavsim: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "uavsim: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
