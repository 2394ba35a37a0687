# The pure library: no middleware, config files, logging, threads or clocks.
add_library(uavsim_core
  interval.cpp
  ivec3.cpp
  rng.cpp
  config.cpp
  state.cpp
  scenario.cpp
  sensing.cpp
  velocity_estimator.cpp
  avoidance.cpp
  resolution.cpp
  guidance.cpp
  control.cpp
  dynamics.cpp
  agent_controller.cpp
  run_tracker.cpp
  simulator.cpp
  statistics.cpp
  separation_assembler.cpp
  sensed_snapshot.cpp
  loss_deadline.cpp
  hex.cpp
)
target_include_directories(uavsim_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavsim_core PUBLIC Eigen3::Eigen Boost::headers PRIVATE uavsim_warnings)
# Bit-identical results wherever the processes run: no FMA contraction and
# no host-specific instruction sets (never -march=native here).
target_compile_options(uavsim_core PRIVATE -ffp-contract=off)
