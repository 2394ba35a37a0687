#include "cli/shm_cleanup.hpp"

#include <cstdio>
#include <filesystem>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace uavsim::cli {

namespace fs = std::filesystem;

namespace {

bool StartsWith(const std::string& s, const std::string& p) { return s.compare(0, p.size(), p) == 0; }

std::set<std::string> FastDdsFiles(const std::string& dir) {
  std::set<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (StartsWith(n, "fastrtps_") || StartsWith(n, "sem.fastrtps_") || StartsWith(n, "fast_datasharing_")) {
      out.insert(n);
    }
  }
  return out;
}

// Port number of "fastrtps_port<P>..." / "sem.fastrtps_port<P>_mutex", or -1.
long PortOf(const std::string& n) {
  const std::string key = "fastrtps_port";
  const auto at = n.find(key);
  if (at == std::string::npos) return -1;
  return std::strtol(n.c_str() + at + key.size(), nullptr, 10);
}

// Pid bits of "fast_datasharing_01.0f.78.fd.2f.57.xx..." (bytes 4-5), or -1.
long DataSharingPid(const std::string& n) {
  unsigned b[6];
  if (std::sscanf(n.c_str(), "fast_datasharing_%x.%x.%x.%x.%x.%x", &b[0], &b[1], &b[2], &b[3], &b[4], &b[5]) != 6) {
    return -1;
  }
  return static_cast<long>(b[4] | (b[5] << 8));
}

// A segment whose lock file nobody holds has no live owner.
bool Unowned(const std::string& dir, const std::string& segment) {
  const std::string lock = dir + "/" + segment + "_el";
  const int fd = ::open(lock.c_str(), O_RDWR);
  if (fd < 0) return true;  // no lock file: nobody can be holding it
  const bool free = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  ::close(fd);
  return free;
}

}  // namespace

ShmCleaner::ShmCleaner(int domain_id, std::string dir)
    : domain_id_(domain_id), dir_(std::move(dir)), before_(FastDdsFiles(dir_)) {}

std::vector<std::string> ShmCleaner::Clean(const std::vector<pid_t>& child_pids) const {
  const long port_lo = 7400 + 250L * domain_id_;
  const long port_hi = port_lo + 249;
  std::set<long> pids;
  for (pid_t p : child_pids) pids.insert(static_cast<long>(p) & 0xffff);
  std::vector<std::string> removed;
  for (const std::string& n : FastDdsFiles(dir_)) {
    if (before_.count(n) != 0) continue;
    bool ours = false;
    if (const long port = PortOf(n); port >= 0) {
      ours = port >= port_lo && port <= port_hi;
    } else if (StartsWith(n, "fast_datasharing_")) {
      ours = pids.count(DataSharingPid(n)) != 0;
    } else if (StartsWith(n, "fastrtps_")) {
      const std::string segment =
          n.size() > 3 && n.compare(n.size() - 3, 3, "_el") == 0 ? n.substr(0, n.size() - 3) : n;
      ours = Unowned(dir_, segment);
    }
    std::error_code ec;
    if (ours && fs::remove(dir_ + "/" + n, ec)) removed.push_back(n);
  }
  return removed;
}

}  // namespace uavsim::cli
