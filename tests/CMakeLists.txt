# Unit tests mirror the source tree; integration tests start real processes.
include(GoogleTest)
# The DDS domain ids of every test that starts participants.
include(${CMAKE_CURRENT_SOURCE_DIR}/domains.cmake)

function(uavsim_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE uavsim_core GTest::gtest_main uavsim_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

uavsim_unit_test(core_interval_test unit/core/interval_test.cpp)
uavsim_unit_test(core_ivec3_test unit/core/ivec3_test.cpp)
uavsim_unit_test(core_rng_test unit/core/rng_test.cpp)
uavsim_unit_test(core_sensing_test unit/core/sensing_test.cpp)
uavsim_unit_test(core_velocity_estimator_test unit/core/velocity_estimator_test.cpp)
uavsim_unit_test(core_avoidance_test unit/core/avoidance_test.cpp)
uavsim_unit_test(core_paper_form_test unit/core/paper_form_test.cpp)
# The reproduction reading of docs/PAPER.md: 900 in-process runs, a few seconds.
uavsim_unit_test(core_paper_reproduction_test unit/core/paper_reproduction_test.cpp)
target_link_libraries(core_paper_reproduction_test PRIVATE uavsim_loader)
target_compile_definitions(core_paper_reproduction_test PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
uavsim_unit_test(core_resolution_test unit/core/resolution_test.cpp)
uavsim_unit_test(core_guidance_test unit/core/guidance_test.cpp)
uavsim_unit_test(core_control_test unit/core/control_test.cpp)
uavsim_unit_test(core_dynamics_test unit/core/dynamics_test.cpp)
uavsim_unit_test(core_agent_controller_test unit/core/agent_controller_test.cpp)
uavsim_unit_test(core_config_test unit/core/config_test.cpp)
uavsim_unit_test(core_scenario_test unit/core/scenario_test.cpp)
uavsim_unit_test(core_state_test unit/core/state_test.cpp)
uavsim_unit_test(core_statistics_test unit/core/statistics_test.cpp)
uavsim_unit_test(core_free_heading_test unit/core/free_heading_test.cpp)
uavsim_unit_test(core_orca_test unit/core/orca_test.cpp)
uavsim_unit_test(core_capture_test unit/core/capture_test.cpp)
# Issue 12's targets on ring_16: 100 in-process runs, under 10 s.
uavsim_unit_test(core_dense_montecarlo_test unit/core/dense_montecarlo_test.cpp)
target_link_libraries(core_dense_montecarlo_test PRIVATE uavsim_loader Threads::Threads)
target_compile_definitions(core_dense_montecarlo_test PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
uavsim_unit_test(core_run_tracker_test unit/core/run_tracker_test.cpp)
uavsim_unit_test(core_step_assembler_test unit/core/step_assembler_test.cpp)
uavsim_unit_test(core_hex_test unit/core/hex_test.cpp)
uavsim_unit_test(core_world_report_test unit/core/world_report_test.cpp)
uavsim_unit_test(core_simulator_test unit/core/simulator_test.cpp)
target_link_libraries(core_simulator_test PRIVATE uavsim_loader)
target_compile_definitions(core_simulator_test PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Swarm scale (issue 11): hub delivery's sensed snapshot, the adaptive loss deadline.
uavsim_unit_test(core_sensed_snapshot_test unit/core/sensed_snapshot_test.cpp)
target_link_libraries(core_sensed_snapshot_test PRIVATE uavsim_loader)
target_compile_definitions(core_sensed_snapshot_test PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
uavsim_unit_test(core_loss_deadline_test unit/core/loss_deadline_test.cpp)

uavsim_unit_test(loader_scenario_loader_test unit/loader/scenario_loader_test.cpp unit/loader/checks_loader_test.cpp
  unit/loader/config_error_test.cpp)
target_link_libraries(loader_scenario_loader_test PRIVATE uavsim_loader)
target_compile_definitions(loader_scenario_loader_test PRIVATE
  UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The run record (record/) and its commands (cli/check, report, export).
uavsim_unit_test(record_writer_test unit/record/record_writer_test.cpp unit/record/run_files_test.cpp
  unit/record/json_text_test.cpp)
uavsim_unit_test(record_mcap_test unit/record/mcap_writer_test.cpp unit/record/foxglove_scene_test.cpp)
target_link_libraries(record_mcap_test PRIVATE uavsim_record)
target_link_libraries(record_writer_test PRIVATE uavsim_record uavsim_loader SQLite::SQLite3)
target_compile_definitions(record_writer_test PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
uavsim_unit_test(cli_checks_test unit/cli/checks_test.cpp)
target_link_libraries(cli_checks_test PRIVATE uavsim_cli uavsim_loader)
target_compile_definitions(cli_checks_test PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_subdirectory(integration_record)
add_subdirectory(web)
add_subdirectory(badinput)
add_subdirectory(fuzz)

if(UAVSIM_BUILD_DDS)
  # The DDS boundary and the process libraries without a network: no
  # participant is created (PX4 pattern: the algorithm library is tested, the
  # thin module is not).
  uavsim_unit_test(dds_unit_test
    unit/dds/conversions_test.cpp
    unit/dds/validation_test.cpp
    unit/dds/profiles_test.cpp
    unit/dds/node_options_test.cpp
    unit/dds/address_list_test.cpp
    unit/dds/guid_test.cpp
    unit/dds/world_watchdog_test.cpp
    unit/dds/instance_filter_test.cpp
    unit/dds/lossy_transport_test.cpp
    unit/dds/node_test.cpp)
  target_link_libraries(dds_unit_test PRIVATE uavsim_dds)
  target_compile_definitions(dds_unit_test PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    UAVSIM_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/unit_out")
  uavsim_unit_test(world_unit_test unit/world/admission_test.cpp)
  target_link_libraries(world_unit_test PRIVATE uavsim_world)
  uavsim_unit_test(monitor_unit_test unit/monitor/recorder_test.cpp)
  target_link_libraries(monitor_unit_test PRIVATE uavsim_monitor uavsim_record uavsim_loader)
  target_compile_definitions(monitor_unit_test PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  uavsim_unit_test(cli_shm_cleanup_test unit/cli/shm_cleanup_test.cpp)
  target_link_libraries(cli_shm_cleanup_test PRIVATE uavsim_cli)
  target_compile_definitions(cli_shm_cleanup_test PRIVATE UAVSIM_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/unit_out")

  add_subdirectory(integration)
  add_subdirectory(security)
  add_subdirectory(interop)
endif()
add_subdirectory(multihost)
add_subdirectory(docker)

# Swarm scale (issue 11): real processes at 64 and 128 agents and a kill under
# load (domains 104, 105, 107 of RESERVED_SWARM, SWARM_128; tests/swarm/swarm_test.sh).
if(UAVSIM_BUILD_DDS AND TARGET uavsim)
  add_test(NAME swarm_dds_hash_64 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/swarm/swarm_test.sh hash
    $<TARGET_FILE_DIR:uavsim-world> $<TARGET_FILE:uavsim> ${PROJECT_SOURCE_DIR} 104 ${CMAKE_CURRENT_BINARY_DIR}/swarm_hash_64 64)
  # Re-enabled with the start handshake by identity (main): 64-agent starts
  # had lost one join (63/64) intermittently before it.
  set_tests_properties(swarm_dds_hash_64 PROPERTIES TIMEOUT 900 LABELS "integration;swarm" RUN_SERIAL TRUE)
  # The same 64 agents with a Discovery Server on the host (domain 107).
  add_test(NAME swarm_dds_hash_64_ds COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/swarm/swarm_test.sh hash-ds
    $<TARGET_FILE_DIR:uavsim-world> $<TARGET_FILE:uavsim> ${PROJECT_SOURCE_DIR} 107 ${CMAKE_CURRENT_BINARY_DIR}/swarm_hash_64_ds 64)
  set_tests_properties(swarm_dds_hash_64_ds PROPERTIES TIMEOUT 900 LABELS "integration;swarm" RUN_SERIAL TRUE)
  # 128 agent processes on one host, with a Discovery Server (ring_128, 240 steps).
  add_test(NAME swarm_dds_hash_128_ds COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/swarm/swarm_test.sh hash-ds
    $<TARGET_FILE_DIR:uavsim-world> $<TARGET_FILE:uavsim> ${PROJECT_SOURCE_DIR} ${UAVSIM_DOMAIN_SWARM_128}
    ${CMAKE_CURRENT_BINARY_DIR}/swarm_hash_128_ds 128)
  set_tests_properties(swarm_dds_hash_128_ds PROPERTIES TIMEOUT 900 LABELS "integration;swarm" RUN_SERIAL TRUE)
  add_test(NAME swarm_dds_kill_under_load COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/swarm/swarm_test.sh kill
    $<TARGET_FILE_DIR:uavsim-world> $<TARGET_FILE:uavsim> ${PROJECT_SOURCE_DIR} 105 ${CMAKE_CURRENT_BINARY_DIR}/swarm_kill 32 4)
  set_tests_properties(swarm_dds_kill_under_load PROPERTIES TIMEOUT 900 LABELS "integration;swarm" RUN_SERIAL TRUE)
endif()

# The house style: every C and C++ source as .clang-format formats it
# (clang-format-14 from scripts/install-deps.sh; skipped without it).
add_test(NAME style_clang_format COMMAND sh ${PROJECT_SOURCE_DIR}/scripts/check-format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(style_clang_format PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77 LABELS style)
