#include "dds/node.hpp"

#include <cstdio>
#include <exception>

#include <unistd.h>

#include <spdlog/spdlog.h>

#include "core/hex.hpp"
#include "dds/dds_error.hpp"
#include "dds/profiles.hpp"

namespace uavsim::dds {

Node::Node(const NodeOptions& options, const std::string& name)
    : options_(options), log_(MakeLogger(name, options.log_level)) {
  stop_ = std::make_unique<StopSignal>(wakeup_);
  instance_id_ = MakeInstanceId();
  const std::string profiles = ResolveProfilesPath(options_.profiles);
  LoadProfiles(profiles);
  log().debug("profiles {}", profiles);
  participant_ = std::make_unique<Participant>(options_, name, *log_);
}

Node::~Node() = default;

void Node::RenameLogger(const std::string& name) {
  if (log_->name() == name) return;
  auto named = spdlog::get(name);
  log_ = named ? named : MakeLogger(name, options_.log_level);
}

double Node::loss_scale() const { return LossTimeoutScale(options_.loss_percent); }

void Node::PublishJoin(JoinWriter& writer, wire::Role role, std::int32_t requested_slot, bool idle, bool reads_states) {
  wire::Join j;
  j.instance_id(instance_id_);
  j.role(role);
  j.host(HostName());
  j.pid(static_cast<std::uint32_t>(::getpid()));
  j.requested_slot(requested_slot);
  j.idle(idle);
  j.reads_states(reads_states);
  writer.Write(j);
}

void Node::Reject(RejectCounter& counter, dds::Reject why, const std::string& source, const std::string& what,
                  const std::string& context, const std::string& detail) {
  if (counter.Count(why, source)) {
    log().warn("{}rejected a {} sample from {} ({}{}); further rejects from it are counted, not logged", context, what,
               source, ToString(why), detail);
  }
}

bool Node::WorldMatched(const WorldWatchdog& watchdog, const TickReader& ticks, const AssignReader& assigns) {
  const std::string& p = watchdog.pinned();
  return !p.empty() && (ticks.matched().Has(p) || assigns.matched().Has(p));
}

std::optional<int> Node::CheckWorld(WorldWatchdog& watchdog, const TickReader& ticks, const AssignReader& assigns,
                                    std::uint64_t run_id) {
  const bool matched = WorldMatched(watchdog, ticks, assigns);
  switch (watchdog.Check(WorldWatchdog::Clock::now(), matched, ticks.alive_writers())) {
    case WorldWatchdog::Verdict::kFine: return std::nullopt;
    case WorldWatchdog::Verdict::kSilent:
      log().error("no tick from the world for {:.1f} s in run {}: world lost, exiting", watchdog.limit_s(),
                  core::Hex16(run_id));
      return kExitWorldLost;
    case WorldWatchdog::Verdict::kGone:
      log().error("the world is gone ({}): world lost, exiting",
                  matched ? "its tick writer's liveliness lapsed for more than " +
                                fmt::format("{:.0f} s", watchdog.start_timeout_s())
                          : std::string("its participant left"));
      return kExitWorldLost;
  }
  return std::nullopt;
}

int RunNodeMain(const char* program, CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  app.failure_message(CLI::FailureMessage::help);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return e.get_exit_code() == 0 ? kExitOk : kExitUsage;
  }
  try {
    return body();
  } catch (const ProfileError& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return kExitError;
  }
}

}  // namespace uavsim::dds
