# DDS-Security (tests/security/dds_security_test.sh): a secured run keeps the
# golden hash, participants without a valid certificate can neither join nor
# inject states, and nothing of the payload is plaintext on the wire.
# DDS domains: SECURITY in tests/domains.cmake (two per mode).
add_executable(uavsim-rogue rogue_participant.cpp)
target_link_libraries(uavsim-rogue PRIVATE uavsim_dds uavsim_warnings)

if(TARGET uavsim)
  set(security_test_domain ${UAVSIM_DOMAIN_SECURITY})
  foreach(mode hash rogue wire)
    math(EXPR security_test_domain2 "${security_test_domain} + 1")
    add_test(NAME dds_security_${mode}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dds_security_test.sh ${mode}
        ${PROJECT_BINARY_DIR}/bin $<TARGET_FILE:uavsim> $<TARGET_FILE:uavsim-rogue> ${PROJECT_SOURCE_DIR}
        ${CMAKE_CURRENT_BINARY_DIR}/work-${mode} ${security_test_domain} ${security_test_domain2})
    set_tests_properties(dds_security_${mode} PROPERTIES TIMEOUT 240 SKIP_RETURN_CODE 77 LABELS "integration;security")
    math(EXPR security_test_domain "${security_test_domain} + 2")
  endforeach()
endif()

# dds/security and the --secure / --identity options, without a network.
add_executable(security_options_test security_options_test.cpp)
target_link_libraries(security_options_test PRIVATE uavsim_dds GTest::gtest_main uavsim_warnings)
gtest_discover_tests(security_options_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60 LABELS security)
