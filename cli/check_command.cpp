#include "cli/check_command.hpp"

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "cli/checks.hpp"
#include "loader/scenario_loader.hpp"
#include "record/record_reader.hpp"

namespace uavsim::cli {
namespace {

struct Options {
  std::string record;
  std::string checks;
  std::optional<std::int64_t> run;
};

int Run(const Options& opt) {
  try {
    // The checks file first: a bad one is reported even without a record.
    const loader::Checks checks = loader::LoadChecksFile(opt.checks);
    const record::RecordReader reader(opt.record);
    std::vector<std::int64_t> ids;
    if (opt.run) {
      ids.push_back(reader.Run(*opt.run).run_id);
    } else {
      for (const record::RunRow& r : reader.Runs()) ids.push_back(r.run_id);
    }
    if (ids.empty()) {
      std::cerr << "uavsim: error: check: " << opt.record << ": the record holds no runs\n";
      return 2;
    }
    const std::vector<CheckResult> results = EvaluateChecks(checks, reader, ids);
    std::cout << "record " << opt.record << ", checks " << opt.checks << ": " << ids.size()
              << (ids.size() == 1 ? " run\n" : " runs\n");
    std::int64_t shown = -1;
    std::size_t failed = 0;
    for (const CheckResult& r : results) {
      if (r.run_id != shown) {
        shown = r.run_id;
        if (r.run_id == 0) {
          std::cout << "all runs:\n";
        } else {
          const record::RunRow run = reader.Run(r.run_id);
          std::cout << "run " << run.run_id << " (" << run.scenario << ", seed " << run.seed
                    << (run.perturbed ? ", perturbed" : "") << ", " << run.source << "):\n";
        }
      }
      char line[96];
      std::snprintf(line, sizeof line, "  %s  %-32s ", r.pass ? "PASS" : "FAIL", r.name.c_str());
      std::cout << line << r.measured << "\n";
      if (!r.pass) ++failed;
    }
    if (failed == 0) {
      std::cout << "all " << results.size() << " checks passed\n";
      return 0;
    }
    std::cout << failed << " of " << results.size() << " checks FAILED\n";
    return 1;
  } catch (const loader::ConfigError& e) {
    std::cerr << e.what() << "\n";
  } catch (const record::RecordError& e) {
    std::cerr << "uavsim: error: check: " << e.what() << "\n";
  } catch (const std::invalid_argument& e) {
    std::cerr << "uavsim: error: check: " << e.what() << "\n";
  }
  return 2;
}

}  // namespace

std::function<int()> AddCheckCommand(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("check", "Check a run record against expectations (exit 0 pass, 1 fail, 2 bad input)");
  cmd->add_option("record", opt->record, "Run record (SQLite .db)")->required();
  cmd->add_option("checks", opt->checks, "Checks YAML file (config/checks/*.yaml)")->required();
  cmd->add_option("--run", opt->run, "Check only this run id (default: every run in the record)");
  return [cmd, opt]() { return *cmd ? Run(*opt) : -1; };
}

}  // namespace uavsim::cli
