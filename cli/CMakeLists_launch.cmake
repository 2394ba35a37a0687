# Included from cli/CMakeLists.txt when UAVSIM_BUILD_DDS is on.
# uavsim_launch: `uavsim run` in distributed mode (fork/exec of the node
# executables, signal forwarding, /dev/shm clean-up). No Fast DDS here: it
# only starts processes.
add_library(uavsim_launch STATIC
  ${CMAKE_CURRENT_LIST_DIR}/launch.cpp
  ${CMAKE_CURRENT_LIST_DIR}/child_process.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shm_cleanup.cpp
)
target_include_directories(uavsim_launch PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavsim_launch PUBLIC uavsim_node_options uavsim_loader uavsim_record uavsim_core CLI11::CLI11 PRIVATE uavsim_warnings)
# `uavsim run` finds the node executables next to itself: they are built in
# ${PROJECT_BINARY_DIR}/bin, and so is uavsim when this file is included
# after its add_executable (else FindNodeBinaries also tries ../bin).
add_dependencies(uavsim_launch uavsim-world uavsim-agent uavsim-monitor)
if(TARGET uavsim)
  set_target_properties(uavsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()
