# uavsim-monitor: the recorder of a domain's runs.
add_executable(uavsim-monitor
  main.cpp
  monitor_node.cpp
  file_recorder.cpp
)
target_link_libraries(uavsim-monitor PRIVATE uavsim_dds uavsim_loader uavsim_core uavsim_warnings)
set_target_properties(uavsim-monitor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
