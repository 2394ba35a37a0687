# Integration tests: real uavsim-world / -agent / -monitor processes over
# Fast DDS, each test on a DDS domain id of its own (tests/domains.cmake), every wait
# bounded, processes stopped by PID even when a test fails.
add_executable(integration_tests
  process_harness.cpp
  determinism_test.cpp
  fault_test.cpp
  rogue_test.cpp
  loss_test.cpp
)
target_link_libraries(integration_tests PRIVATE uavsim_cli uavsim_loader uavsim_record uavsim_core GTest::gtest_main
  Threads::Threads uavsim_warnings)
target_compile_definitions(integration_tests PRIVATE
  UAVSIM_BIN_DIR="${PROJECT_BINARY_DIR}/bin"
  UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  UAVSIM_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/out")
add_dependencies(integration_tests uavsim-world uavsim-agent uavsim-monitor)
uavsim_domain_definitions(integration_tests DETERMINISM_S1 DETERMINISM_S2 DETERMINISM_S3 DETERMINISM_MONTECARLO
  FAULT_AGENT_KILLED FAULT_AGENT_LEFT FAULT_WORLD_KILLED FAULT_BAD_SCENARIO FAULT_JOIN_TIMEOUT ROGUE_S2 ROGUE_S2_P2P ROGUE_S3
  LOSS_S1_1 LOSS_S1_5 LOSS_S2_1 LOSS_S2_5 LOSS_S3_1 LOSS_S3_5 CLI_RUN_HASH CLI_RUN_SIGTERM CLI_RUN_AGENT_KILLED CLI_RUN_LOCAL_DS)

# The lossy transport against a late reader's history (two participants in
# one process: no uavsim process).
add_executable(lossy_history_test lossy_history_test.cpp)
target_link_libraries(lossy_history_test PRIVATE uavsim_dds GTest::gtest_main uavsim_warnings)
target_compile_definitions(lossy_history_test PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
uavsim_domain_definitions(lossy_history_test LOSS_HISTORY)
gtest_discover_tests(lossy_history_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS integration)

add_executable(reader_hook_test reader_hook_test.cpp)
target_link_libraries(reader_hook_test PRIVATE uavsim_dds GTest::gtest_main uavsim_warnings)
target_compile_definitions(reader_hook_test PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
uavsim_domain_definitions(reader_hook_test READER_HOOK)
gtest_discover_tests(reader_hook_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60 LABELS integration)

# The rogue participant of rogue_test.cpp.
add_executable(rogue_publisher rogue_publisher.cpp)
target_link_libraries(rogue_publisher PRIVATE uavsim_dds uavsim_warnings)
target_compile_definitions(integration_tests PRIVATE UAVSIM_ROGUE="$<TARGET_FILE:rogue_publisher>")
add_dependencies(integration_tests rogue_publisher)
if(TARGET uavsim)
  target_sources(integration_tests PRIVATE cli_run_test.cpp)
  target_compile_definitions(integration_tests PRIVATE UAVSIM_CLI="$<TARGET_FILE:uavsim>")
  add_dependencies(integration_tests uavsim)
endif()
# Each test has its own domain, so they may run in parallel (ctest -j).
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS integration)

# The monitor's SQLite run record (`uavsim run SCENARIO --record DB`) of the
# paper's scenarios, seed 1, checked against config/checks/ like the
# in-process record (tests/integration_record/): domains DDS_RECORD.
if(TARGET uavsim)
  set(dds_record_domain ${UAVSIM_DOMAIN_DDS_RECORD})
  foreach(s s1_intersection s2_head_on s3_concentric)
    add_test(NAME dds_record_check_${s} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/dds_record_test.sh
      $<TARGET_FILE:uavsim> ${PROJECT_SOURCE_DIR}/config/scenarios/${s}.yaml
      ${PROJECT_SOURCE_DIR}/config/checks/${s}.yaml ${dds_record_domain}
      ${CMAKE_CURRENT_BINARY_DIR}/dds_record_${s}.db ${CMAKE_CURRENT_BINARY_DIR}/out/dds_record_${s})
    set_tests_properties(dds_record_check_${s} PROPERTIES TIMEOUT 120 LABELS integration)
    math(EXPR dds_record_domain "${dds_record_domain} + 1")
  endforeach()
  # The same record with the monitor reading every agent's states instead of
  # the world's one sample a step (--state-feed agents).
  add_test(NAME dds_record_check_s3_concentric_agents_feed COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/dds_record_test.sh
    $<TARGET_FILE:uavsim> ${PROJECT_SOURCE_DIR}/config/scenarios/s3_concentric.yaml
    ${PROJECT_SOURCE_DIR}/config/checks/s3_concentric.yaml ${UAVSIM_DOMAIN_DDS_RECORD_AGENTS_FEED}
    ${CMAKE_CURRENT_BINARY_DIR}/dds_record_s3_agents_feed.db ${CMAKE_CURRENT_BINARY_DIR}/out/dds_record_s3_agents_feed
    agents)
  set_tests_properties(dds_record_check_s3_concentric_agents_feed PROPERTIES TIMEOUT 120 LABELS integration)
endif()

# A monitor killed with SIGKILL mid-run leaves a valid record with every
# committed step (domain DDS_MONITOR_KILLED).
if(TARGET uavsim)
  # Distributed Monte Carlo equals the in-process study.
  add_test(NAME montecarlo_distributed_matches_in_process COMMAND sh
    ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo_distributed_test.sh $<TARGET_FILE:uavsim>
    ${PROJECT_SOURCE_DIR}/config/scenarios/s3_concentric.yaml ${UAVSIM_DOMAIN_MONTECARLO_DISTRIBUTED}
    ${CMAKE_CURRENT_BINARY_DIR}/montecarlo_distributed)
  set_tests_properties(montecarlo_distributed_matches_in_process PROPERTIES TIMEOUT 300 LABELS integration)
  # A monitor SIGKILLed and restarted mid-run continues the record exactly
  # (domains MONITOR_RESTART: db, file).
  set(restart_domain ${UAVSIM_DOMAIN_MONITOR_RESTART})
  foreach(mode db file)
    add_test(NAME dds_monitor_restart_${mode} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/dds_monitor_restart_test.sh
      ${mode} ${PROJECT_BINARY_DIR}/bin $<TARGET_FILE:uavsim> ${PROJECT_SOURCE_DIR}/config/scenarios/s3_concentric.yaml
      ${PROJECT_SOURCE_DIR}/config/checks/s3_concentric.yaml ${restart_domain}
      ${CMAKE_CURRENT_BINARY_DIR}/monitor_restart_${mode})
    set_tests_properties(dds_monitor_restart_${mode} PROPERTIES TIMEOUT 180 LABELS integration)
    math(EXPR restart_domain "${restart_domain} + 1")
  endforeach()
  add_test(NAME dds_record_monitor_killed COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/dds_monitor_kill_test.sh
    $<TARGET_FILE:uavsim> ${PROJECT_SOURCE_DIR}/config/scenarios/s3_concentric.yaml ${UAVSIM_DOMAIN_DDS_MONITOR_KILLED}
    ${CMAKE_CURRENT_BINARY_DIR}/dds_monitor_killed.db ${CMAKE_CURRENT_BINARY_DIR}/out/dds_monitor_killed 3)
  set_tests_properties(dds_record_monitor_killed PROPERTIES TIMEOUT 150 LABELS integration)
endif()

