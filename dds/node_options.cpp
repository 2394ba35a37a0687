#include "dds/node_options.hpp"

#include <algorithm>
#include <cmath>

namespace uavsim::dds {

double LossTimeoutScale(int loss_percent) {
  if (loss_percent <= 0) return 1.0;
  if (loss_percent >= 100) return 1e6;  // nothing gets through
  const double through = std::pow(1.0 - loss_percent / 100.0, 3);  // heartbeat, ack/nack, data
  const double periods = std::log(1e-6) / std::log(1.0 - through);
  return std::max(1.0, periods / 7.0);
}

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
