// uavsim-monitor: records a domain's runs. See monitor_node.hpp.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "dds/dds_error.hpp"

#include "monitor/db_recorder.hpp"
#include "monitor/file_recorder.hpp"
#include "monitor/monitor_node.hpp"

int main(int argc, char** argv) {
  uavsim::monitor::MonitorOptions options;
  CLI::App app{"uavsim-monitor: records every run of a DDS domain"};
  app.failure_message(CLI::FailureMessage::help);
  uavsim::dds::AddNodeOptions(app, options.node);
  app.add_option("--out", options.out_dir, "directory of the run records");
  app.add_option("--record", options.record_path,
                 "write the runs into this SQLite run record (created or appended to) instead of files under --out");
  app.add_option("--world-timeout-s", options.world_timeout_s, "in a run, exit when no tick came for this long")
      ->check(CLI::PositiveNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return e.get_exit_code() == 0 ? 0 : 2;
  }
  try {
    std::unique_ptr<uavsim::monitor::RunRecorder> recorder;
    if (options.record_path.empty()) {
      recorder = std::make_unique<uavsim::monitor::FileRecorder>(options.out_dir);
    } else {
      recorder = std::make_unique<uavsim::monitor::DbRecorder>(options.record_path);
    }
    uavsim::monitor::MonitorNode node(options, std::move(recorder));
    return node.Run();
  } catch (const uavsim::dds::ProfileError& e) {
    std::fprintf(stderr, "uavsim-monitor: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "uavsim-monitor: %s\n", e.what());
    return uavsim::monitor::kExitError;
  }
}
