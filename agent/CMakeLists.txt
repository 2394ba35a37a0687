# The agent: a library (the node, unit-testable) and the thin uavsim-agent.
add_library(uavsim_agent STATIC agent_node.cpp)
target_include_directories(uavsim_agent PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavsim_agent PUBLIC uavsim_dds uavsim_loader uavsim_core PRIVATE uavsim_warnings)

add_executable(uavsim-agent main.cpp)
target_link_libraries(uavsim-agent PRIVATE uavsim_agent uavsim_warnings)
# Beside the other uavsim executables, where `uavsim run` looks for them.
set_target_properties(uavsim-agent PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
