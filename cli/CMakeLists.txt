add_library(uavsim_cli_common STATIC summary.cpp montecarlo_table.cpp)
target_link_libraries(uavsim_cli_common PUBLIC uavsim_core PRIVATE uavsim_warnings)

# The run record's commands: run --record, check, report, export.
add_library(uavsim_cli_record STATIC
  run_recorder.cpp
  checks.cpp
  check_command.cpp
  report_command.cpp
  export_command.cpp
)
target_link_libraries(uavsim_cli_record
  PUBLIC uavsim_record uavsim_core uavsim_cli_common CLI11::CLI11
  PRIVATE uavsim_loader yaml-cpp uavsim_warnings)
target_compile_definitions(uavsim_cli_record PRIVATE UAVSIM_VERSION="${PROJECT_VERSION}"
  UAVSIM_GIT_REVISION="${UAVSIM_GIT_REVISION}" UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# `uavsim report` runs this script; it is looked for next to the binary first.
configure_file(report/uavsim_report.py ${CMAKE_CURRENT_BINARY_DIR}/uavsim_report.py COPYONLY)

if(UAVSIM_BUILD_DDS)
  # uavsim_launch: starting world, monitor and agents as child processes.
  include(${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists_launch.cmake)
endif()

add_executable(uavsim main.cpp montecarlo_command.cpp)
target_link_libraries(uavsim PRIVATE uavsim_cli_common uavsim_core uavsim_loader CLI11::CLI11 Threads::Threads uavsim_warnings)
target_compile_definitions(uavsim PRIVATE UAVSIM_VERSION="${PROJECT_VERSION}"
  UAVSIM_GIT_REVISION="${UAVSIM_GIT_REVISION}")
target_link_libraries(uavsim PRIVATE uavsim_cli_record)
if(UAVSIM_BUILD_DDS)
  target_link_libraries(uavsim PRIVATE uavsim_launch)
  target_compile_definitions(uavsim PRIVATE UAVSIM_WITH_DDS)
endif()
