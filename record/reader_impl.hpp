// RecordReader's private state, shared by record_reader.cpp and
// record_csv.cpp. Private to record/.
#pragma once

#include <string>

#include "record/record_reader.hpp"
#include "record/sqlite_db.hpp"

namespace uavsim::record {

struct RecordReader::Impl {
  Database db;
  explicit Impl(const std::string& path) : db(path, true) {}
};

}  // namespace uavsim::record
