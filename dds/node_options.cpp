#include "dds/node_options.hpp"

namespace uavsim::dds {

void AddSharedNodeOptions(CLI::App& app, NodeOptions& options) {
  app.add_option("--profiles", options.profiles,
                 "Fast DDS XML profiles (default: FASTRTPS_DEFAULT_PROFILES_FILE, else the installed or "
                 "source config/dds/uavsim_profiles.xml)")
      ->check(CLI::ExistingFile);
  app.add_option("--loss-percent", options.loss_percent,
                 "test: drop this percentage of sent RTPS messages (data, heartbeat, ack/nack, gap) over "
                 "Fast DDS's lossy UDP test transport, shared memory and data-sharing off")
      ->check(CLI::Range(0, 100));
}

std::vector<std::string> ForwardedNodeArgs(const NodeOptions& options) {
  std::vector<std::string> args;
  if (!options.profiles.empty()) {
    args.push_back("--profiles");
    args.push_back(options.profiles);
  }
  if (options.loss_percent > 0) {
    args.push_back("--loss-percent");
    args.push_back(std::to_string(options.loss_percent));
  }
  return args;
}

}  // namespace uavsim::dds
