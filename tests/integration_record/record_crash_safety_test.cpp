// A writer killed with SIGKILL mid-run leaves a valid record holding every
// step up to its last commit, with the run still 'running'; the record can
// be appended to afterwards.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <chrono>
#include <string>
#include <thread>

#include "record/record_reader.hpp"
#include "record/record_writer.hpp"
#include "tests/unit/record/record_test_util.hpp"

namespace uavsim::record {
namespace {

constexpr int kBatch = 5;

// Reads what the child printed so far (up to `timeout_ms` for more).
bool ReadSome(int fd, std::string& out, int timeout_ms) {
  pollfd p{fd, POLLIN, 0};
  if (poll(&p, 1, timeout_ms) <= 0) return false;
  char buf[256];
  const ssize_t n = read(fd, buf, sizeof buf);
  if (n <= 0) return false;
  out.append(buf, static_cast<std::size_t>(n));
  return true;
}

long long LastCommitted(const std::string& out, int* count) {
  long long last = -1;
  *count = 0;
  for (std::size_t pos = out.find("committed "); pos != std::string::npos; pos = out.find("committed ", pos + 1)) {
    const std::size_t end = out.find('\n', pos);
    if (end == std::string::npos) break;  // a line still being written
    last = std::stoll(out.substr(pos + 10, end - pos - 10));
    ++*count;
  }
  return last;
}

TEST(RecordCrashSafety, SigkillMidRunLeavesEveryCommittedStep) {
  const std::string path = testing::TempRecordPath("crash");
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    dup2(fds[1], STDOUT_FILENO);
    close(fds[0]);
    close(fds[1]);
    execl(UAVSIM_CRASH_WRITER, UAVSIM_CRASH_WRITER, path.c_str(), std::to_string(kBatch).c_str(), "5", "100000",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  std::string out;
  int commits = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (LastCommitted(out, &commits), commits < 4 && std::chrono::steady_clock::now() < deadline) {
    ReadSome(fds[0], out, 1000);
  }
  // Kill it between commits, in the middle of a batch.
  std::this_thread::sleep_for(std::chrono::milliseconds(12));
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the writer ended by itself: " << out;
  while (ReadSome(fds[0], out, 0)) {
  }
  close(fds[0]);
  const long long last_printed = LastCommitted(out, &commits);
  ASSERT_GE(commits, 4) << out;

  // A valid SQLite database...
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &st, nullptr), SQLITE_OK);
  ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(st, 0)), "ok");
  sqlite3_finalize(st);
  sqlite3_close(db);

  // ...and a uavsim record with every step up to the last commit.
  const RecordReader r(path);
  const std::vector<RunRow> runs = r.Runs();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].status, "running");
  EXPECT_FALSE(runs[0].outcome);
  const std::vector<core::StepRecord> steps = r.Steps(runs[0].run_id);
  ASSERT_FALSE(steps.empty());
  const long long last = static_cast<long long>(steps.back().step);
  // A commit may have finished just before the kill, its line not yet printed.
  EXPECT_TRUE(last == last_printed || last == last_printed + kBatch) << last << " vs printed " << last_printed;
  EXPECT_EQ((last + 1) % kBatch, 0) << "a partial batch is in the record";
  for (std::size_t k = 0; k < steps.size(); ++k) {
    ASSERT_EQ(steps[k].step, k);
    ASSERT_EQ(steps[k].states.size(), 2u);
    EXPECT_EQ(steps[k].states, testing::SyntheticStep(k).states) << "step " << k;
  }
  EXPECT_TRUE(r.Gaps(runs[0].run_id).empty());

  // The record stays usable: a new writer appends a second run.
  RecordWriter w(path);
  EXPECT_EQ(w.BeginRun(testing::TwoAgents(), RunInfo{}), runs[0].run_id + 1);
}

}  // namespace
}  // namespace uavsim::record
