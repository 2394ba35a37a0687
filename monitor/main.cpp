// uavsim-monitor: records a domain's runs. See monitor_node.hpp.
#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include "dds/node.hpp"
#include "monitor/monitor_node.hpp"

int main(int argc, char** argv) {
  uavsim::monitor::MonitorOptions options;
  std::string out_dir = "out";
  CLI::App app{"uavsim-monitor: records every run of a DDS domain into an SQLite run record"};
  uavsim::dds::AddNodeOptions(app, options.node);
  app.add_option("--out", out_dir, "directory of the run record <DIR>/record.db (when --record is not given)");
  app.add_option("--record", options.record_path, "the SQLite run record to write (created or appended to)");
  app.add_option("--world-timeout-s", options.world_timeout_s, "in a run, exit when no tick came for this long")
      ->check(CLI::PositiveNumber);
  return uavsim::dds::RunNodeMain("uavsim-monitor", app, argc, argv, [&] {
    if (options.record_path.empty()) {
      std::filesystem::create_directories(out_dir);
      options.record_path = (std::filesystem::path(out_dir) / "record.db").string();
    }
    uavsim::monitor::MonitorNode node(options);
    return node.Run();
  });
}
