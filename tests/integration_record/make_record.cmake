# Records `uavsim run --in-process SCENARIO --seed S [EXTRA] --record DB` for
# each S in SEEDS, into a fresh DB (or appended to it if APPEND is set).
# Usage: cmake -DUAVSIM=... -DSCENARIO=... -DSEEDS=1;2 -DDB=... [-DEXTRA=--perturb] [-DAPPEND=1] -P make_record.cmake
if(NOT APPEND)
  file(REMOVE ${DB} ${DB}-wal ${DB}-shm)
endif()
foreach(seed IN LISTS SEEDS)
  execute_process(COMMAND ${UAVSIM} run --in-process ${SCENARIO} --seed ${seed} ${EXTRA} --record ${DB}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "uavsim run exited ${rc}")
  endif()
endforeach()
