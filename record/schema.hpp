// The run record's SQLite schema (documented in record/SCHEMA.md): creating
// it in an empty database and recognising an existing record. Private to
// record/.
#pragma once

#include <string>

namespace uavsim::record {

class Database;

// The version written to meta.schema_version and PRAGMA user_version.
// Readers refuse records with a newer version.
inline constexpr int kSchemaVersion = 1;
// PRAGMA application_id of a uavsim record: "UAVS" in ASCII.
inline constexpr int kApplicationId = 0x55415653;

// Opens the record as a writer: creates the schema if the database is empty,
// otherwise checks it is a uavsim record of a known version. Sets WAL mode.
// Throws RecordError naming the path.
void PrepareForWriting(Database& db, const std::string& created_by);

// Checks that `db` is a uavsim record this version can read. Throws
// RecordError naming the path ("not a uavsim run record (...)").
void CheckIsRecord(Database& db);

}  // namespace uavsim::record
