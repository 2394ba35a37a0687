// uavsim-monitor: records a domain's runs. See monitor_node.hpp.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "dds/node.hpp"
#include "monitor/live_feed.hpp"
#include "monitor/live_server.hpp"
#include "monitor/monitor_node.hpp"

int main(int argc, char** argv) {
  uavsim::monitor::MonitorOptions options;
  CLI::App app{"uavsim-monitor: records every run of a DDS domain into an SQLite run record"};
  uavsim::dds::AddNodeOptions(app, options.node);
  std::string out_dir = "out";
  app.add_option("--out", out_dir, "directory of the run record <DIR>/record.db (when --record is not given)");
  app.add_option("--record", options.record_path, "the SQLite run record to write (created or appended to)");
  app.add_option("--world-timeout-s", options.world_timeout_s, "in a run, exit when no tick came for this long")
      ->check(CLI::PositiveNumber);
  app.add_option("--repair-wait-s", options.repair_wait_s,
                 "after a run's outcome, wait at most this long for its missing states before recording a gap")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  const std::map<std::string, uavsim::monitor::MonitorOptions::StateFeed> feeds{
      {"world", uavsim::monitor::MonitorOptions::StateFeed::kWorld},
      {"agents", uavsim::monitor::MonitorOptions::StateFeed::kAgents}};
  app.add_option("--state-feed", options.state_feed,
                 "where the recorded states come from: world (the world's one sample a step of the states it "
                 "accepted) or agents (every agent's own samples; N deliveries a step)")
      ->transform(CLI::CheckedTransformer(feeds, CLI::ignore_case))
      ->capture_default_str();
  std::optional<std::uint16_t> live_port;
  uavsim::monitor::LiveServerOptions live;
  app.add_option("--live", live_port, "serve the live view on this TCP port: a 3-D web page and foxglove.websocket.v1");
  app.add_option("--live-address", live.address, "listen address of the live view")->capture_default_str();
  app.add_option("--web-dir", live.web_dir, "directory of the live page (default: the source tree's web/)");
  return uavsim::dds::RunNodeMain("uavsim-monitor", app, argc, argv, [&] {
    if (options.record_path.empty()) {
      std::filesystem::create_directories(out_dir);
      options.record_path = (std::filesystem::path(out_dir) / "record.db").string();
    }
    std::unique_ptr<uavsim::monitor::LiveServer> server;
    std::unique_ptr<uavsim::monitor::LiveFeed> feed;
    if (live_port) {
      if (live.web_dir.empty()) {
        const char* env = std::getenv("UAVSIM_WEB_DIR");
        live.web_dir = env && *env ? env : UAVSIM_WEB_DIR;
      }
      live.port = *live_port;
      server = std::make_unique<uavsim::monitor::LiveServer>(live);
      feed = std::make_unique<uavsim::monitor::LiveFeed>(*server);
      options.live = feed.get();
      std::fprintf(stderr, "uavsim-monitor: live view on http://%s:%u/ (foxglove.websocket.v1 on ws://%s:%u)\n",
                   live.address.c_str(), server->port(), live.address.c_str(), server->port());
      if (!std::filesystem::exists(live.web_dir + "/node_modules/three/build/three.module.js")) {
        std::fprintf(stderr,
                     "uavsim-monitor: %s/node_modules/three is missing (scripts/install-deps.sh installs it): "
                     "the page will not load\n",
                     live.web_dir.c_str());
      }
    }
    uavsim::monitor::MonitorNode node(options);
    const int rc = node.Run();
    if (server) {
      const uavsim::monitor::LiveStats st = server->stats();
      std::fprintf(stderr,
                   "uavsim-monitor: live view: %llu steps in, %llu shown, %llu clients, %llu frames dropped for "
                   "slow clients\n",
                   static_cast<unsigned long long>(st.steps_in), static_cast<unsigned long long>(st.steps_published),
                   static_cast<unsigned long long>(st.clients), static_cast<unsigned long long>(st.frames_dropped));
    }
    return rc;
  });
}
