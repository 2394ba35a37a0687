#include "cli/report_command.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

extern char** environ;

namespace uavsim::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kScript = "uavsim_report.py";
// The script's exit code when matplotlib or numpy cannot be imported.
constexpr int kMissingModules = 3;

struct Options {
  std::string record;
  std::string out_dir;
  std::optional<long long> run;
};

std::optional<fs::path> FindScript() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  std::vector<fs::path> candidates;
  if (!ec) {
    candidates.push_back(exe.parent_path() / kScript);
    candidates.push_back(exe.parent_path() / ".." / "share" / "uavsim" / kScript);
  }
  candidates.push_back(fs::path(UAVSIM_SOURCE_DIR) / "cli" / "report" / kScript);
  for (const fs::path& p : candidates) {
    if (fs::is_regular_file(p, ec)) return p;
  }
  return std::nullopt;
}

// Runs argv[0] (searched on PATH) and returns its exit code, 127 if it could
// not be started, 128 + signal if it was killed.
int Spawn(const std::vector<std::string>& args, bool quiet) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return 127;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return 127;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 127;
}

std::optional<std::string> FindPython(const fs::path& script) {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("UAVSIM_PYTHON"); env && *env) {
    candidates.push_back(env);
  } else {
    candidates = {"python3", "/usr/bin/python3"};
  }
  for (const std::string& py : candidates) {
    if (Spawn({py, script.string(), "--check-deps"}, true) == 0) return py;
  }
  return std::nullopt;
}

int Run(const Options& opt) {
  const std::optional<fs::path> script = FindScript();
  if (!script) {
    std::cerr << "uavsim: error: report: cannot find " << kScript
              << " next to the uavsim binary or in the source tree\n";
    return 1;
  }
  const std::optional<std::string> python = FindPython(*script);
  if (!python) {
    const char* env = std::getenv("UAVSIM_PYTHON");
    std::cerr << "uavsim: error: report: needs python3 with matplotlib and numpy"
              << (env ? std::string(" ($UAVSIM_PYTHON = ") + env + ")" : std::string())
              << ": install them with `apt-get install python3-matplotlib python3-numpy` "
                 "(scripts/install-deps.sh does), or set UAVSIM_PYTHON to a python3 that has them\n";
    return 1;
  }
  std::vector<std::string> args = {*python, script->string(), opt.record, "-o", opt.out_dir};
  if (opt.run) {
    args.push_back("--run");
    args.push_back(std::to_string(*opt.run));
  }
  const int rc = Spawn(args, false);
  if (rc == 0 || rc == 1 || rc == 2) return rc;
  std::cerr << "uavsim: error: report: " << *python << " " << script->string() << " failed (exit " << rc << ")\n";
  return 1;
}

}  // namespace

std::function<int()> AddReportCommand(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("report", "Plot a run record: PNG figures and an index.html");
  cmd->add_option("record", opt->record, "Run record (SQLite .db)")->required();
  cmd->add_option("-o,--output", opt->out_dir, "Output directory (created if needed)")->required();
  cmd->add_option("--run", opt->run, "Run id of the single-run pages (default: the last run)");
  return [cmd, opt]() { return *cmd ? Run(*opt) : -1; };
}

}  // namespace uavsim::cli
