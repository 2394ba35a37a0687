#include "cli/child_process.hpp"

#include <chrono>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace uavsim::cli {

namespace {

void RedirectTo(const std::string& path, int fd) {
  const int f = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (f >= 0) {
    ::dup2(f, fd);
    ::close(f);
  }
}

}  // namespace

ChildProcess::ChildProcess(std::string name, const std::string& exe, const std::vector<std::string>& args,
                           bool capture_stdout, const std::string& stdout_path, const std::string& stderr_path)
    : name_(std::move(name)) {
  int pipe_fds[2] = {-1, -1};
  if (capture_stdout && ::pipe2(pipe_fds, O_CLOEXEC) != 0) {
    throw std::runtime_error("pipe: " + std::string(std::strerror(errno)));
  }
  std::vector<std::string> argv_s;
  argv_s.push_back(exe);
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t parent = ::getpid();

  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork: " + std::string(std::strerror(errno)));
  if (pid_ == 0) {
    // Child: only async-signal-safe calls until exec.
    ::setpgid(0, 0);  // a terminal's Ctrl-C goes to the launcher, which stops us in order
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);  // the launcher died before prctl
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    if (capture_stdout)
      ::dup2(pipe_fds[1], STDOUT_FILENO);
    else if (!stdout_path.empty())
      RedirectTo(stdout_path, STDOUT_FILENO);
    if (!stderr_path.empty()) RedirectTo(stderr_path, STDERR_FILENO);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  if (capture_stdout) {
    ::close(pipe_fds[1]);
    stdout_fd_ = pipe_fds[0];
  }
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !Poll()) Stop(2.0);
  CloseStdout();
}

void ChildProcess::CloseStdout() {
  if (stdout_fd_ >= 0) ::close(stdout_fd_);
  stdout_fd_ = -1;
}

bool ChildProcess::Poll() {
  if (exit_code_) return true;
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, WNOHANG);
  if (r == pid_) {
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return true;
  }
  return false;
}

bool ChildProcess::WaitFor(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!Poll()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    // waitpid has no timeout; 5 ms polling is bounded and cheap here.
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

void ChildProcess::Signal(int sig) {
  if (!Poll()) ::kill(pid_, sig);
}

int ChildProcess::Stop(double grace_s) {
  Signal(SIGTERM);
  if (!WaitFor(grace_s)) {
    Signal(SIGKILL);
    WaitFor(5.0);
  }
  return exit_code_.value_or(-1);
}

bool LineReader::ReadSome(int fd, std::vector<std::string>& lines) {
  char buf[4096];
  const ssize_t n = ::read(fd, buf, sizeof buf);
  if (n <= 0) {
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) return true;
    if (!partial_.empty()) lines.push_back(partial_);
    partial_.clear();
    return false;
  }
  partial_.append(buf, static_cast<std::size_t>(n));
  std::size_t pos;
  while ((pos = partial_.find('\n')) != std::string::npos) {
    lines.push_back(partial_.substr(0, pos));
    partial_.erase(0, pos + 1);
  }
  return true;
}

}  // namespace uavsim::cli
