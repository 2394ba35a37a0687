#include "dds/node_support.hpp"

#include <csignal>
#include <cstdio>
#include <mutex>
#include <random>
#include <stdexcept>
#include <thread>

#include <sys/prctl.h>
#include <unistd.h>

#include <spdlog/sinks/stdout_color_sinks.h>

#include "dds/participant.hpp"

namespace uavsim::dds {

std::atomic<int> StopSignal::signal_{0};

std::shared_ptr<spdlog::logger> MakeLogger(const std::string& name, const std::string& level) {
  const auto lvl = spdlog::level::from_str(level);
  if (lvl == spdlog::level::off && level != "off") {
    throw std::invalid_argument("unknown log level '" + level + "'");
  }
  auto logger = spdlog::stderr_color_mt(name);
  logger->set_level(lvl);
  logger->set_pattern("%H:%M:%S.%e %^%l%$ [%n] %v");
  logger->flush_on(spdlog::level::info);
  return logger;
}

namespace {
std::mutex stop_target_mutex;
Wakeup* stop_target = nullptr;  // guarded by stop_target_mutex
std::once_flag stop_thread_once;
}  // namespace

StopSignal::StopSignal(Wakeup& wakeup) : wakeup_(&wakeup) {
  // If the launcher dies, its children must not outlive it.
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  {
    std::lock_guard<std::mutex> lock(stop_target_mutex);
    stop_target = wakeup_;
  }
  std::call_once(stop_thread_once, [set]() {
    std::thread([set]() {
      int sig = 0;
      if (sigwait(&set, &sig) == 0) {
        signal_.store(sig);
        std::lock_guard<std::mutex> lock(stop_target_mutex);
        if (stop_target != nullptr) stop_target->Notify();
      }
    }).detach();
  });
}

StopSignal::~StopSignal() {
  std::lock_guard<std::mutex> lock(stop_target_mutex);
  if (stop_target == wakeup_) stop_target = nullptr;
}

std::string HostName() {
  char buf[256] = {0};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown-host";
  return buf;
}

std::string MakeInstanceId() {
  std::random_device rd;
  char hex[16];
  std::snprintf(hex, sizeof hex, "%08x", static_cast<unsigned>(rd()));
  return HostName() + "/" + std::to_string(::getpid()) + "/" + hex;
}

void AddNodeOptions(CLI::App& app, NodeOptions& options) {
  app.add_option("--domain", options.domain_id, "DDS domain id")->required()->check(CLI::Range(0, kMaxDomainId));
  AddSharedNodeOptions(app, options);
  app.add_option("--identity", options.identity,
                 "DDS-Security identity: a sub-directory of the --secure directory (default: the process's "
                 "role, world, monitor or agent)")
      ->needs("--secure");
  app.add_option("--log-level", options.log_level, "trace|debug|info|warn|error|critical|off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));
}

}  // namespace uavsim::dds
