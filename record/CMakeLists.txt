# The run record: an SQLite database written by `uavsim run --record` and the
# monitor, read by check/export/report (schema: SCHEMA.md); the MCAP writer and
# the Foxglove scene of a run (export --mcap, the monitor's live view).
add_library(uavsim_record STATIC
  sqlite_db.cpp
  schema.cpp
  record_writer.cpp
  record_reader.cpp
  record_csv.cpp
  run_files.cpp
  record_decisions.cpp
  mcap_writer.cpp
  foxglove_schemas.cpp
  foxglove_scene.cpp
  json_text.cpp
)
target_include_directories(uavsim_record PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavsim_record
  PUBLIC uavsim_core
  PRIVATE SQLite::SQLite3 uavsim_warnings)
