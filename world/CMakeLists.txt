# uavsim-world: the clock of a distributed run.
add_executable(uavsim-world
  main.cpp
  admission.cpp
  world_node.cpp
  world_run.cpp
)
target_link_libraries(uavsim-world PRIVATE uavsim_dds uavsim_loader uavsim_core uavsim_warnings)
set_target_properties(uavsim-world PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
