// A local child process started with fork/exec: in its own process group,
// with SIGTERM sent to it by the kernel if the launcher dies
// (PR_SET_PDEATHSIG), optionally with its stdout on a pipe. Used by
// `uavsim run` and by the integration tests. Stop() is SIGTERM, then SIGKILL
// after a grace period; the destructor stops and reaps a child still running,
// so no child outlives its owner.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace uavsim::cli {

class ChildProcess {
 public:
  // Starts `exe` with `args` (argv[1..]). stdout goes to a pipe if
  // `capture_stdout`, else to `stdout_path` if not empty, else is inherited;
  // stderr to `stderr_path` if not empty, else inherited. Throws
  // std::runtime_error if fork or pipe fails; an exec failure shows as exit
  // code 127.
  ChildProcess(std::string name, const std::string& exe, const std::vector<std::string>& args,
               bool capture_stdout = false, const std::string& stdout_path = "", const std::string& stderr_path = "");
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  const std::string& name() const { return name_; }
  pid_t pid() const { return pid_; }
  int stdout_fd() const { return stdout_fd_; }  // -1 if not captured
  void CloseStdout();

  // Reaps the child if it exited (non-blocking). True if it has exited.
  bool Poll();
  bool running() { return !Poll(); }
  // Exit code, or 128 + signal if killed; nullopt while running.
  std::optional<int> exit_code() const { return exit_code_; }
  // Waits up to `timeout_s` for the child to exit. True if it did.
  bool WaitFor(double timeout_s);
  void Signal(int sig);
  // SIGTERM, wait `grace_s`, then SIGKILL; reaps. Returns the exit code.
  int Stop(double grace_s);

 private:
  std::string name_;
  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  std::optional<int> exit_code_;
};

// Splits a pipe's bytes into lines (for a child's captured stdout).
class LineReader {
 public:
  // Reads what is available on `fd` (non-blocking use: call after poll()).
  // Returns false at end of file.
  bool ReadSome(int fd, std::vector<std::string>& lines);

 private:
  std::string partial_;
};

}  // namespace uavsim::cli
