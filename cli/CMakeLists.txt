# cli/: `uavsim` is one library (every command; everything but main) and the
# executable. The library is what tests link.
set(uavsim_cli_sources
  summary.cpp
  montecarlo_table.cpp
  montecarlo_command.cpp
  run_recorder.cpp
  checks.cpp
  check_command.cpp
  report_command.cpp
  export_command.cpp
)
if(UAVSIM_BUILD_DDS)
  # `uavsim run` distributed: fork/exec of the node executables, signal
  # forwarding, /dev/shm clean-up. No Fast DDS here: it only starts processes.
  list(APPEND uavsim_cli_sources
    launch.cpp
    child_process.cpp
    shm_cleanup.cpp
  )
endif()
add_library(uavsim_cli STATIC ${uavsim_cli_sources})
target_include_directories(uavsim_cli PUBLIC ${PROJECT_SOURCE_DIR})
# The launcher's own domains are 1..kAutoDomainLast (cli/launch.hpp); tests/domains.cmake keeps tests above.
target_link_libraries(uavsim_cli
  PUBLIC uavsim_record uavsim_loader uavsim_core CLI11::CLI11 Threads::Threads
  PRIVATE uavsim_warnings)
target_compile_definitions(uavsim_cli PRIVATE UAVSIM_VERSION="${PROJECT_VERSION}"
  UAVSIM_GIT_REVISION="${UAVSIM_GIT_REVISION}" UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(UAVSIM_BUILD_DDS)
  target_link_libraries(uavsim_cli PUBLIC uavsim_node_options)
  target_compile_definitions(uavsim_cli PUBLIC UAVSIM_WITH_DDS)
  # `uavsim run` finds the node executables next to itself (FindNodeBinaries).
  add_dependencies(uavsim_cli uavsim-world uavsim-agent uavsim-monitor)
endif()
# `uavsim report` runs this script; it is looked for next to the binary first.
configure_file(report/uavsim_report.py ${CMAKE_CURRENT_BINARY_DIR}/uavsim_report.py COPYONLY)

add_executable(uavsim main.cpp)
target_link_libraries(uavsim PRIVATE uavsim_cli uavsim_warnings)
target_compile_definitions(uavsim PRIVATE UAVSIM_VERSION="${PROJECT_VERSION}"
  UAVSIM_GIT_REVISION="${UAVSIM_GIT_REVISION}")
# uavsim stays in build/cli (the README's commands); FindNodeBinaries finds
# the node executables in ../bin.
