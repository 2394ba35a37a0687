// Removal of the /dev/shm files Fast DDS leaves behind when its processes are
// killed (FASTDDS_NOTES.md). Fast DDS 2.9 names them:
//   fastrtps_port<P>[_el], sem.fastrtps_port<P>_mutex   port P of a domain
//       (7400 + 250 * domain .. + 249 with the default port mapping)
//   fast_datasharing_<guid prefix, dotted>_<entity>      bytes 4-5 of the
//       prefix are the creating process's pid (low 16 bits, little endian)
//   fastrtps_<16 hex>[_el]                               a shm segment whose
//       "_el" file is flock()ed by its live owner
// Take a snapshot before starting the children; after they have all exited,
// Clean() removes the files that are new and provably theirs: ports of their
// domain, data-sharing segments of their pids, and segments nobody holds.
#pragma once

#include <set>
#include <string>
#include <vector>

#include <sys/types.h>

namespace uavsim::cli {

class ShmCleaner {
 public:
  // Snapshot of the Fast DDS files present now; `dir` is normally /dev/shm.
  explicit ShmCleaner(int domain_id, std::string dir = "/dev/shm");
  // Removes the files described above; returns the names removed.
  std::vector<std::string> Clean(const std::vector<pid_t>& child_pids) const;

 private:
  int domain_id_;
  std::string dir_;
  std::set<std::string> before_;
};

}  // namespace uavsim::cli
