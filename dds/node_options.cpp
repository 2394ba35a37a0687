#include "dds/node_options.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "dds/address_list.hpp"

namespace uavsim::dds {

namespace {

CLI::Validator AddressListValidator(std::uint16_t default_port) {
  return CLI::Validator(
      [default_port](std::string& text) -> std::string {
        try {
          ParseAddressList(text, default_port);
          return "";
        } catch (const AddressError& e) {
          return e.what();
        }
      },
      "HOST[:PORT][,...]");
}

}  // namespace

double LossTimeoutScale(int loss_percent) {
  if (loss_percent <= 0) return 1.0;
  if (loss_percent >= 100) return 1e6;                             // nothing gets through
  const double through = std::pow(1.0 - loss_percent / 100.0, 3);  // heartbeat, ack/nack, data
  const double periods = std::log(1e-6) / std::log(1.0 - through);
  return std::max(1.0, periods / 7.0);
}

void AddSharedNodeOptions(CLI::App& app, NodeOptions& options) {
  app.add_option("--profiles", options.profiles,
                 "Fast DDS XML profiles (default: FASTRTPS_DEFAULT_PROFILES_FILE, else the installed or "
                 "source config/dds/uavsim_profiles.xml)")
      ->check(CLI::ExistingFile);
  auto* server = app.add_option("--discovery-server", options.discovery_server,
                                "Discover through Fast DDS Discovery Server(s) HOST[:PORT][,...] (port default 11811; "
                                "entry i is the server started with `fastdds discovery -i i`); UDP only")
                     ->envname("UAVSIM_DISCOVERY_SERVER")
                     ->check(AddressListValidator(kDefaultDiscoveryServerPort));
  app.add_option("--peers", options.peers,
                 "Discover by unicast to these initial peers HOST[:PORT][,...] (list every host of the run; "
                 "without a port, the domain's well-known discovery ports); UDP only")
      ->envname("UAVSIM_PEERS")
      ->check(AddressListValidator(0))
      ->excludes(server);
  app.add_option("--secure", options.secure_dir,
                 "DDS-Security on: the directory made by scripts/make-security.sh (CAs, governance, "
                 "one sub-directory per identity)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--loss-percent", options.loss_percent,
                 "test: drop this percentage of the sent datagrams, each at random (discovery included), over "
                 "Fast DDS's UDP test transport, shared memory and data-sharing off")
      ->check(CLI::Range(0, 100));
}

std::vector<std::string> ForwardedNodeArgs(const NodeOptions& options) {
  std::vector<std::string> args;
  if (!options.profiles.empty()) {
    args.push_back("--profiles");
    args.push_back(options.profiles);
  }
  if (!options.discovery_server.empty()) {
    args.push_back("--discovery-server");
    args.push_back(options.discovery_server);
  }
  if (!options.peers.empty()) {
    args.push_back("--peers");
    args.push_back(options.peers);
  }
  if (!options.secure_dir.empty()) {
    // Absolute: a child may resolve it from another directory.
    args.push_back("--secure");
    args.push_back(std::filesystem::absolute(options.secure_dir).string());
  }
  if (options.loss_percent > 0) {
    args.push_back("--loss-percent");
    args.push_back(std::to_string(options.loss_percent));
  }
  return args;
}

}  // namespace uavsim::dds
