# Checks a `uavsim export --csv DIR` directory: one CSV per table of the
# record schema, each opening with its header row, and the states of every
# step of S1 with seed 1 (2 agents x 112 states: steps 0..111).
# Usage: cmake -DDIR=... -P check_export.cmake
set(tables meta runs agents states separations events decisions commands pairs gaps)
foreach(t IN LISTS tables)
  if(NOT EXISTS ${DIR}/${t}.csv)
    message(FATAL_ERROR "${DIR}/${t}.csv is missing")
  endif()
  file(STRINGS ${DIR}/${t}.csv header LIMIT_COUNT 1)
  set(want "run_id,")
  if(t STREQUAL "meta")
    set(want "key,value")
  endif()
  string(FIND "${header}" "${want}" at)
  if(NOT at EQUAL 0)
    message(FATAL_ERROR "${t}.csv: header '${header}' does not start with '${want}'")
  endif()
endforeach()
file(STRINGS ${DIR}/states.csv lines)
list(LENGTH lines n)
if(NOT n EQUAL 225)
  message(FATAL_ERROR "states.csv has ${n} lines, want 1 header + 224 states")
endif()
