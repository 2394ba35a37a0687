# The monitor: a library (the node and the recording pipeline, unit-testable) and the thin uavsim-monitor.
add_library(uavsim_monitor STATIC
  monitor_node.cpp
  recorder.cpp
  live_feed.cpp
  live_server.cpp
)
target_include_directories(uavsim_monitor PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavsim_monitor PUBLIC uavsim_dds uavsim_loader uavsim_record uavsim_core
  PRIVATE uavsim_warnings Boost::boost Threads::Threads)
target_compile_definitions(uavsim_monitor PRIVATE UAVSIM_VERSION="${PROJECT_VERSION}"
  UAVSIM_GIT_REVISION="${UAVSIM_GIT_REVISION}")

add_executable(uavsim-monitor main.cpp)
target_link_libraries(uavsim-monitor PRIVATE uavsim_monitor uavsim_warnings)
# The live page (web/) and its three.js (web/node_modules, scripts/install-deps.sh).
target_compile_definitions(uavsim-monitor PRIVATE UAVSIM_WEB_DIR="${PROJECT_SOURCE_DIR}/web")
set_target_properties(uavsim-monitor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
