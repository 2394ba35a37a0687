# The run record end to end: the paper's scenarios recorded in process with
# seed 1 and checked against config/checks/, rendered, exported, and a
# writer killed mid-run.
find_program(UAVSIM_PYTHON3 NAMES python3 REQUIRED)
set(rec ${CMAKE_CURRENT_BINARY_DIR})
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
set(data ${PROJECT_SOURCE_DIR}/tests/data/checks)

add_executable(record_crash_writer record_crash_writer.cpp)
target_link_libraries(record_crash_writer PRIVATE uavsim_record uavsim_warnings)
add_executable(record_crash_safety_test record_crash_safety_test.cpp)
target_link_libraries(record_crash_safety_test PRIVATE uavsim_record SQLite::SQLite3 GTest::gtest_main uavsim_warnings)
target_compile_definitions(record_crash_safety_test PRIVATE UAVSIM_CRASH_WRITER="$<TARGET_FILE:record_crash_writer>")
add_dependencies(record_crash_safety_test record_crash_writer)
gtest_discover_tests(record_crash_safety_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

foreach(s s1_intersection s2_head_on s3_concentric)
  add_test(NAME record_run_${s} COMMAND ${CMAKE_COMMAND} -DUAVSIM=$<TARGET_FILE:uavsim>
    -DSCENARIO=${PROJECT_SOURCE_DIR}/config/scenarios/${s}.yaml -DSEEDS=1 -DDB=${rec}/${s}.db
    -P ${CMAKE_CURRENT_SOURCE_DIR}/make_record.cmake)
  set_tests_properties(record_run_${s} PROPERTIES FIXTURES_SETUP record_${s})
  add_test(NAME record_check_${s} COMMAND ${CMAKE_COMMAND}
    "-DCMD=$<TARGET_FILE:uavsim>;check;${rec}/${s}.db;${PROJECT_SOURCE_DIR}/config/checks/${s}.yaml" -DEXPECT=0
    "-DMATCH=all [0-9]+ checks passed" -P ${expect})
  set_tests_properties(record_check_${s} PROPERTIES FIXTURES_REQUIRED record_${s})
endforeach()

# Doctored checks must fail (1), bad input must be refused (2).
add_test(NAME record_check_wrong_hash_fails COMMAND ${CMAKE_COMMAND}
  "-DCMD=$<TARGET_FILE:uavsim>;check;${rec}/s1_intersection.db;${data}/s1_wrong_hash.yaml" -DEXPECT=1
  "-DMATCH=FAIL  state_hash +[0-9a-f]+, want 0123456789abcdef" -P ${expect})
add_test(NAME record_check_bad_checks_file COMMAND ${CMAKE_COMMAND}
  "-DCMD=$<TARGET_FILE:uavsim>;check;${rec}/s1_intersection.db;${data}/bad_key.yaml" -DEXPECT=2
  "-DMATCH=bad_key.yaml:3:1: no_colision: unknown key" -P ${expect})
add_test(NAME record_check_not_a_record COMMAND ${CMAKE_COMMAND}
  "-DCMD=$<TARGET_FILE:uavsim>;check;${data}/bad_key.yaml;${PROJECT_SOURCE_DIR}/config/checks/s1_intersection.yaml"
  -DEXPECT=2 "-DMATCH=bad_key.yaml: not a uavsim run record" -P ${expect})
add_test(NAME record_check_no_such_run COMMAND ${CMAKE_COMMAND}
  "-DCMD=$<TARGET_FILE:uavsim>;check;${rec}/s1_intersection.db;${PROJECT_SOURCE_DIR}/config/checks/s1_intersection.yaml;--run;99"
  -DEXPECT=2 "-DMATCH=no run 99" -P ${expect})
set_tests_properties(record_check_wrong_hash_fails record_check_bad_checks_file record_check_no_such_run
  PROPERTIES FIXTURES_REQUIRED record_s1_intersection)

# Export.
add_test(NAME record_export_csv COMMAND $<TARGET_FILE:uavsim> export ${rec}/s1_intersection.db --csv ${rec}/s1_csv)
set_tests_properties(record_export_csv PROPERTIES FIXTURES_REQUIRED record_s1_intersection
  FIXTURES_SETUP export_s1)
add_test(NAME record_export_csv_files COMMAND ${CMAKE_COMMAND} -DDIR=${rec}/s1_csv
  -P ${CMAKE_CURRENT_SOURCE_DIR}/check_export.cmake)
set_tests_properties(record_export_csv_files PROPERTIES FIXTURES_REQUIRED export_s1)

# Reports: one run (S3), and a many-run record with the Monte-Carlo page.
add_test(NAME record_run_montecarlo COMMAND ${CMAKE_COMMAND} -DUAVSIM=$<TARGET_FILE:uavsim>
  -DSCENARIO=${PROJECT_SOURCE_DIR}/config/scenarios/s2_head_on.yaml "-DSEEDS=1;2;3;4;5;6" -DEXTRA=--perturb
  -DDB=${rec}/montecarlo.db -P ${CMAKE_CURRENT_SOURCE_DIR}/make_record.cmake)
set_tests_properties(record_run_montecarlo PROPERTIES FIXTURES_SETUP record_montecarlo)
set(single trajectories_top.png trajectories_3d.png clearance.png commands.png)
add_test(NAME record_report_s3 COMMAND $<TARGET_FILE:uavsim> report ${rec}/s3_concentric.db -o ${rec}/s3_report)
set_tests_properties(record_report_s3 PROPERTIES FIXTURES_REQUIRED record_s3_concentric FIXTURES_SETUP report_s3
  TIMEOUT 120)
add_test(NAME record_report_s3_pngs COMMAND ${UAVSIM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py
  ${rec}/s3_report 1000x800 ${single})
set_tests_properties(record_report_s3_pngs PROPERTIES FIXTURES_REQUIRED report_s3)
add_test(NAME record_report_montecarlo COMMAND $<TARGET_FILE:uavsim> report ${rec}/montecarlo.db -o ${rec}/mc_report
  --run 2)
set_tests_properties(record_report_montecarlo PROPERTIES FIXTURES_REQUIRED record_montecarlo
  FIXTURES_SETUP report_montecarlo TIMEOUT 120)
add_test(NAME record_report_montecarlo_pngs COMMAND ${UAVSIM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py
  ${rec}/mc_report 1000x800 ${single} montecarlo.png)
set_tests_properties(record_report_montecarlo_pngs PROPERTIES FIXTURES_REQUIRED report_montecarlo)
add_test(NAME record_report_not_a_record COMMAND ${CMAKE_COMMAND}
  "-DCMD=$<TARGET_FILE:uavsim>;report;${data}/bad_key.yaml;-o;${rec}/bad_report" -DEXPECT=2
  "-DMATCH=not a uavsim run record" -P ${expect})
add_test(NAME record_report_without_matplotlib COMMAND ${CMAKE_COMMAND}
  "-DCMD=$<TARGET_FILE:uavsim>;report;${rec}/s1_intersection.db;-o;${rec}/no_report" -DEXPECT=1
  "-DMATCH=needs python3 with matplotlib and numpy" -P ${expect})
set_tests_properties(record_report_without_matplotlib PROPERTIES FIXTURES_REQUIRED record_s1_intersection
  ENVIRONMENT UAVSIM_PYTHON=/nonexistent/python3)
