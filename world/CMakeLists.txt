# The world: a library (admission, the node, the lockstep run) and the thin uavsim-world.
add_library(uavsim_world STATIC
  admission.cpp
  world_node.cpp
  world_run.cpp
)
target_include_directories(uavsim_world PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavsim_world PUBLIC uavsim_dds uavsim_loader uavsim_core PRIVATE uavsim_warnings)

add_executable(uavsim-world main.cpp)
target_link_libraries(uavsim-world PRIVATE uavsim_world uavsim_warnings)
set_target_properties(uavsim-world PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
