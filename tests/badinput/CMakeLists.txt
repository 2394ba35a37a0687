# Bad configuration and CLI misuse at the process level (issue 7, part 1):
# the malformed files in scenario/ and checks/ against validate, run
# (distributed and in-process), montecarlo, check and uavsim-world.
add_executable(badinput_test bad_config_test.cpp)
target_link_libraries(badinput_test PRIVATE GTest::gtest_main uavsim_warnings)
add_dependencies(badinput_test uavsim)
target_compile_definitions(badinput_test PRIVATE
  UAVSIM_BADINPUT_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  UAVSIM_CLI="$<TARGET_FILE:uavsim>")
if(UAVSIM_BUILD_DDS)
  add_dependencies(badinput_test uavsim-world uavsim-agent uavsim-monitor)
  target_compile_definitions(badinput_test PRIVATE UAVSIM_WITH_DDS
    UAVSIM_WORLD="$<TARGET_FILE:uavsim-world>"
    UAVSIM_AGENT="$<TARGET_FILE:uavsim-agent>"
    UAVSIM_MONITOR="$<TARGET_FILE:uavsim-monitor>")
endif()
uavsim_domain_definitions(badinput_test BADINPUT)
gtest_discover_tests(badinput_test TEST_PREFIX "badinput." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
