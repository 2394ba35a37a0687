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
  free_heading.cpp
  orca.cpp
  guidance.cpp
  control.cpp
  dynamics.cpp
  agent_controller.cpp
  run_tracker.cpp
  simulator.cpp
  statistics.cpp
  step_assembler.cpp
  sensed_snapshot.cpp
  loss_deadline.cpp
  hex.cpp
  world_report.cpp
)
target_include_directories(uavsim_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavsim_core PUBLIC Eigen3::Eigen Boost::headers PRIVATE uavsim_warnings)
# Bit-identical results wherever the processes run: no FMA contraction and
# no host-specific instruction sets (never -march=native here). PUBLIC: the
# interval operators are inline in core/interval.hpp, so every includer
# compiles them.
target_compile_options(uavsim_core PUBLIC -ffp-contract=off)
