// uavsim-monitor: records a domain's runs. See monitor_node.hpp.
#include <memory>

#include <CLI/CLI.hpp>

#include "dds/node.hpp"
#include "monitor/db_recorder.hpp"
#include "monitor/file_recorder.hpp"
#include "monitor/monitor_node.hpp"

int main(int argc, char** argv) {
  uavsim::monitor::MonitorOptions options;
  CLI::App app{"uavsim-monitor: records every run of a DDS domain"};
  uavsim::dds::AddNodeOptions(app, options.node);
  app.add_option("--out", options.out_dir, "directory of the run records");
  app.add_option("--record", options.record_path,
                 "write the runs into this SQLite run record (created or appended to) instead of files under --out");
  app.add_option("--world-timeout-s", options.world_timeout_s, "in a run, exit when no tick came for this long")
      ->check(CLI::PositiveNumber);
  return uavsim::dds::RunNodeMain("uavsim-monitor", app, argc, argv, [&] {
    std::unique_ptr<uavsim::monitor::RunRecorder> recorder;
    if (options.record_path.empty()) {
      recorder = std::make_unique<uavsim::monitor::FileRecorder>(options.out_dir);
    } else {
      recorder = std::make_unique<uavsim::monitor::DbRecorder>(options.record_path);
    }
    uavsim::monitor::MonitorNode node(options, std::move(recorder));
    return node.Run();
  });
}
