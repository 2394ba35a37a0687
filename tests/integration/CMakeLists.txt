# Integration tests: real uavsim-world / -agent / -monitor processes over
# Fast DDS, each test on a DDS domain id of its own (180..183, 201..232), every wait
# bounded, processes stopped by PID even when a test fails.
add_executable(integration_tests
  process_harness.cpp
  determinism_test.cpp
  fault_test.cpp
  rogue_test.cpp
  loss_test.cpp
)
target_link_libraries(integration_tests PRIVATE uavsim_launch uavsim_loader uavsim_record uavsim_core GTest::gtest_main
  Threads::Threads uavsim_warnings)
target_compile_definitions(integration_tests PRIVATE
  UAVSIM_BIN_DIR="${PROJECT_BINARY_DIR}/bin"
  UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  UAVSIM_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/out")
add_dependencies(integration_tests uavsim-world uavsim-agent uavsim-monitor)

# The rogue participant of rogue_test.cpp (domains 130..139 are the
# rogue-input and message-loss tests').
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
# in-process record (tests/integration_record/): domains 180..182.
if(TARGET uavsim)
  set(dds_record_domain 180)
  foreach(s s1_intersection s2_head_on s3_concentric)
    add_test(NAME dds_record_check_${s} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/dds_record_test.sh
      $<TARGET_FILE:uavsim> ${PROJECT_SOURCE_DIR}/config/scenarios/${s}.yaml
      ${PROJECT_SOURCE_DIR}/config/checks/${s}.yaml ${dds_record_domain}
      ${CMAKE_CURRENT_BINARY_DIR}/dds_record_${s}.db ${CMAKE_CURRENT_BINARY_DIR}/out/dds_record_${s})
    set_tests_properties(dds_record_check_${s} PROPERTIES TIMEOUT 120 LABELS integration)
    math(EXPR dds_record_domain "${dds_record_domain} + 1")
  endforeach()
endif()

# A monitor killed with SIGKILL mid-run leaves a valid record with every
# committed step (domain 183).
if(TARGET uavsim)
  # Distributed Monte Carlo equals the in-process study (domain 150).
  add_test(NAME montecarlo_distributed_matches_in_process COMMAND sh
    ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo_distributed_test.sh $<TARGET_FILE:uavsim>
    ${PROJECT_SOURCE_DIR}/config/scenarios/s3_concentric.yaml 150 ${CMAKE_CURRENT_BINARY_DIR}/montecarlo_distributed)
  set_tests_properties(montecarlo_distributed_matches_in_process PROPERTIES TIMEOUT 300 LABELS integration)
  # A monitor SIGKILLed and restarted mid-run continues the record exactly
  # (domains 151, 152).
  set(restart_domain 151)
  foreach(mode db file)
    add_test(NAME dds_monitor_restart_${mode} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/dds_monitor_restart_test.sh
      ${mode} ${PROJECT_BINARY_DIR}/bin $<TARGET_FILE:uavsim> ${PROJECT_SOURCE_DIR}/config/scenarios/s3_concentric.yaml
      ${PROJECT_SOURCE_DIR}/config/checks/s3_concentric.yaml ${restart_domain}
      ${CMAKE_CURRENT_BINARY_DIR}/monitor_restart_${mode})
    set_tests_properties(dds_monitor_restart_${mode} PROPERTIES TIMEOUT 180 LABELS integration)
    math(EXPR restart_domain "${restart_domain} + 1")
  endforeach()
  add_test(NAME dds_record_monitor_killed COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/dds_monitor_kill_test.sh
    $<TARGET_FILE:uavsim> ${PROJECT_SOURCE_DIR}/config/scenarios/s3_concentric.yaml 183
    ${CMAKE_CURRENT_BINARY_DIR}/dds_monitor_killed.db ${CMAKE_CURRENT_BINARY_DIR}/out/dds_monitor_killed 3)
  set_tests_properties(dds_record_monitor_killed PROPERTIES TIMEOUT 150 LABELS integration)
endif()

