# uavsim-monitor: the recorder of a domain's runs.
add_executable(uavsim-monitor
  main.cpp
  monitor_node.cpp
  file_recorder.cpp
  db_recorder.cpp
  live_feed.cpp
  live_server.cpp
)
target_link_libraries(uavsim-monitor PRIVATE uavsim_dds uavsim_loader uavsim_record uavsim_core uavsim_warnings
  Boost::boost Threads::Threads)
# The live page (web/) and its three.js (web/node_modules, scripts/install-deps.sh).
target_compile_definitions(uavsim-monitor PRIVATE UAVSIM_WEB_DIR="${PROJECT_SOURCE_DIR}/web")
target_compile_definitions(uavsim-monitor PRIVATE UAVSIM_VERSION="${PROJECT_VERSION}"
  UAVSIM_GIT_REVISION="${UAVSIM_GIT_REVISION}")
set_target_properties(uavsim-monitor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
