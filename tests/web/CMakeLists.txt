# The MCAP export read back with @mcap/core, and the live view (WebSocket
# client, headless Chromium) during real runs. Node packages come from
# web/node_modules (scripts/install-deps.sh); Chromium is Debian's.
find_program(UAVSIM_NODE NAMES node nodejs)
if(NOT UAVSIM_NODE)
  message(WARNING "node not found: the MCAP and live-view tests are not built (run scripts/install-deps.sh)")
  return()
endif()
set(rec ${PROJECT_BINARY_DIR}/tests/integration_record)
set(out ${CMAKE_CURRENT_BINARY_DIR})
set(expect ${PROJECT_SOURCE_DIR}/tests/integration_record/expect_exit.cmake)
set(node_env NODE_PATH=${PROJECT_SOURCE_DIR}/web/node_modules)

# S3 recorded in process (fixture of integration_record), exported and read.
add_test(NAME record_export_mcap COMMAND $<TARGET_FILE:uavsim> export ${rec}/s3_concentric.db --mcap ${out}/s3.mcap)
set_tests_properties(record_export_mcap PROPERTIES FIXTURES_REQUIRED record_s3_concentric FIXTURES_SETUP mcap_s3)
add_test(NAME record_export_mcap_read COMMAND ${UAVSIM_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/mcap_export_test.cjs
  ${out}/s3.mcap ${rec}/s3_concentric.db 1)
set_tests_properties(record_export_mcap_read PROPERTIES FIXTURES_REQUIRED mcap_s3 ENVIRONMENT "${node_env}"
  TIMEOUT 60)

# A Monte-Carlo record: one chosen run; none chosen or an unknown one is an error.
add_test(NAME record_export_mcap_run COMMAND $<TARGET_FILE:uavsim> export ${rec}/montecarlo.db --mcap ${out}/mc2.mcap
  --run 2)
set_tests_properties(record_export_mcap_run PROPERTIES FIXTURES_REQUIRED record_montecarlo FIXTURES_SETUP mcap_mc)
add_test(NAME record_export_mcap_run_read COMMAND ${UAVSIM_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/mcap_export_test.cjs
  ${out}/mc2.mcap ${rec}/montecarlo.db 2)
set_tests_properties(record_export_mcap_run_read PROPERTIES FIXTURES_REQUIRED mcap_mc ENVIRONMENT "${node_env}"
  TIMEOUT 60)
add_test(NAME record_export_mcap_ambiguous COMMAND ${CMAKE_COMMAND}
  "-DCMD=$<TARGET_FILE:uavsim>;export;${rec}/montecarlo.db;--mcap;${out}/none.mcap" -DEXPECT=2
  "-DMATCH=holds 6 runs \\(ids 1..6\\): choose one with --run ID" -P ${expect})
add_test(NAME record_export_mcap_unknown_run COMMAND ${CMAKE_COMMAND}
  "-DCMD=$<TARGET_FILE:uavsim>;export;${rec}/montecarlo.db;--mcap;${out}/none.mcap;--run;99" -DEXPECT=2
  "-DMATCH=--run 99: no such run \\(the record holds runs 1..6\\)" -P ${expect})
set_tests_properties(record_export_mcap_ambiguous record_export_mcap_unknown_run PROPERTIES
  FIXTURES_REQUIRED record_montecarlo)
add_test(NAME record_export_mcap_not_a_record COMMAND ${CMAKE_COMMAND}
  "-DCMD=$<TARGET_FILE:uavsim>;export;${PROJECT_SOURCE_DIR}/tests/data/checks/bad_key.yaml;--mcap;${out}/none.mcap"
  -DEXPECT=2 "-DMATCH=bad_key.yaml: not a uavsim run record" -P ${expect})
add_test(NAME record_export_needs_a_format COMMAND ${CMAKE_COMMAND}
  "-DCMD=$<TARGET_FILE:uavsim>;export;${rec}/montecarlo.db" -DEXPECT=2 "-DMATCH=--csv, --mcap or --run-files" -P ${expect})
# None of the refused exports left a file behind.
add_test(NAME record_export_mcap_nothing_written COMMAND ${UAVSIM_NODE} -e
  "for (const f of process.argv.slice(1)) if (require('fs').existsSync(f)) { console.error(f + ' exists'); process.exit(1); }"
  ${out}/none.mcap ${out}/none.mcap.partial)
set_tests_properties(record_export_mcap_nothing_written PROPERTIES DEPENDS
  "record_export_mcap_ambiguous;record_export_mcap_unknown_run;record_export_mcap_not_a_record")

if(UAVSIM_BUILD_DDS)
  # Real distributed runs with --live on DDS domains LIVE_WEBSOCKET and LIVE_PAGE
  # (tests/domains.cmake; ports 28112, 28113).
  add_test(NAME live_websocket_client COMMAND ${UAVSIM_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/live_ws_test.cjs
    $<TARGET_FILE:uavsim> ${PROJECT_SOURCE_DIR}/config/scenarios/ring_8.yaml 28112 ${UAVSIM_DOMAIN_LIVE_WEBSOCKET})
  add_test(NAME live_page_chromium COMMAND ${UAVSIM_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/live_page_test.cjs
    $<TARGET_FILE:uavsim> ${PROJECT_SOURCE_DIR}/config/scenarios/ring_8.yaml 28113 ${UAVSIM_DOMAIN_LIVE_PAGE} 8 ${out}/live_page.png)
  set_tests_properties(live_websocket_client live_page_chromium PROPERTIES ENVIRONMENT "${node_env}" TIMEOUT 180)
endif()
