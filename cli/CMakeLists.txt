add_library(uavsim_cli_common STATIC summary.cpp montecarlo_table.cpp)
target_link_libraries(uavsim_cli_common PUBLIC uavsim_core PRIVATE uavsim_warnings)

if(UAVSIM_BUILD_DDS)
  # uavsim_launch: starting world, monitor and agents as child processes.
  include(${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists_launch.cmake)
endif()

add_executable(uavsim main.cpp montecarlo_command.cpp)
target_link_libraries(uavsim PRIVATE uavsim_cli_common uavsim_core uavsim_loader CLI11::CLI11 Threads::Threads uavsim_warnings)
target_compile_definitions(uavsim PRIVATE UAVSIM_VERSION="${PROJECT_VERSION}"
  UAVSIM_GIT_REVISION="${UAVSIM_GIT_REVISION}")
if(UAVSIM_BUILD_DDS)
  target_link_libraries(uavsim PRIVATE uavsim_launch)
  target_compile_definitions(uavsim PRIVATE UAVSIM_WITH_DDS)
endif()
