# Runs CMD (a ;-list) and fails unless it exits with EXPECT and, if MATCH is
# given, its output (stdout and stderr) matches the regular expression MATCH.
# Usage: cmake -DCMD=a;b;c -DEXPECT=1 [-DMATCH=regex] -P expect_exit.cmake
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT "${rc}" STREQUAL "${EXPECT}")
  message(FATAL_ERROR "exit ${rc}, want ${EXPECT}: ${CMD}")
endif()
if(DEFINED MATCH AND NOT "${out}${err}" MATCHES "${MATCH}")
  message(FATAL_ERROR "the output does not match '${MATCH}'")
endif()
