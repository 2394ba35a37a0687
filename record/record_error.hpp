// The error of the run record: a file that cannot be opened, is not a uavsim
// record, has a newer schema, or an SQLite failure. The message names the
// record's path, e.g. "out/run.db: not a uavsim run record (no meta table)".
#pragma once

#include <stdexcept>

namespace uavsim::record {

class RecordError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace uavsim::record
