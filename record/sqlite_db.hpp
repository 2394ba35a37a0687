// A thin RAII layer over the SQLite C API for record/: one connection and
// prepared statements. Every failure throws RecordError with the record's
// path and SQLite's message. Private to record/ (not installed, not
// included by the public headers).
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <optional>
#include <string>

#include "record/record_error.hpp"

namespace uavsim::record {

class Database;

class Statement {
 public:
  Statement(Database& db, const std::string& sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // Bind by 1-based index. Null for std::nullopt.
  Statement& Bind(int i, std::int64_t v);
  Statement& Bind(int i, double v);
  Statement& Bind(int i, const std::string& v);
  Statement& BindNull(int i);
  Statement& BindOpt(int i, const std::optional<double>& v);

  // Steps once: true if a row is available, false when done.
  bool Step();
  // Runs a statement that returns no rows, then resets it for reuse.
  void Run();
  void Reset();

  int Columns() const;
  std::string ColumnName(int i) const;
  bool IsNull(int i) const;
  int ColumnType(int i) const;  // SQLITE_INTEGER, SQLITE_FLOAT, SQLITE_TEXT, SQLITE_BLOB, SQLITE_NULL
  std::int64_t Int(int i) const;
  double Real(int i) const;
  std::string Text(int i) const;
  std::optional<double> OptReal(int i) const;

 private:
  Database& db_;
  sqlite3_stmt* stmt_ = nullptr;
  std::string sql_;
};

class Database {
 public:
  // Opens `path` read-write (creating it) or read-only. Throws RecordError.
  Database(const std::string& path, bool read_only);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  void Exec(const std::string& sql);
  bool TableExists(const std::string& name);
  std::int64_t LastInsertRowid() const;

  [[noreturn]] void Fail(const std::string& what) const;  // adds the path and sqlite's message
  const std::string& path() const { return path_; }
  sqlite3* handle() { return db_; }

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
};

}  // namespace uavsim::record
