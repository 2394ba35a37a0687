# uavsim-agent: one UAV process over DDS.
add_executable(uavsim-agent
  main.cpp
  agent_node.cpp
)
target_link_libraries(uavsim-agent PRIVATE uavsim_dds uavsim_loader uavsim_core uavsim_warnings)
# Beside the other uavsim executables, where `uavsim run` looks for them.
set_target_properties(uavsim-agent PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
