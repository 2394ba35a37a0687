# Multi-host runs (issue 6): discovery settings without a network, a routed
# network-namespace topology (root; skipped otherwise), and the container
# files (compose, Dockerfile) checked without a container engine.
# DDS domains: MULTIHOST_* in tests/domains.cmake.
if(UAVSIM_BUILD_DDS)
  add_executable(multihost_discovery_test discovery_test.cpp)
  target_link_libraries(multihost_discovery_test PRIVATE uavsim_dds GTest::gtest_main uavsim_warnings)
  target_compile_definitions(multihost_discovery_test PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(multihost_discovery_test TEST_PREFIX multihost. DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60 LABELS dds)
endif()

if(UAVSIM_BUILD_DDS AND TARGET uavsim)
  # S3 across four namespaces on separate subnets behind a router: once with
  # the Discovery Server, once with initial peers (first two domains of
  # MULTIHOST_NETNS_S3; the third for the control run without multi-host discovery). Skipped (77) without root.
  add_test(NAME multihost_netns_s3
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/netns_test.sh $<TARGET_FILE_DIR:uavsim-world>
      $<TARGET_FILE:uavsim> ${PROJECT_SOURCE_DIR} s3_concentric ${UAVSIM_DOMAIN_MULTIHOST_NETNS_S3}
      ${CMAKE_CURRENT_BINARY_DIR}/netns)
  set_tests_properties(multihost_netns_s3 PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS "integration;multihost")
  # The same with 8 agents, several per host namespace (3, 3, 2).
  add_test(NAME multihost_netns_ring8
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/netns_test.sh $<TARGET_FILE_DIR:uavsim-world>
      $<TARGET_FILE:uavsim> ${PROJECT_SOURCE_DIR} ring_8 ${UAVSIM_DOMAIN_MULTIHOST_NETNS_RING8}
      ${CMAKE_CURRENT_BINARY_DIR}/netns_ring8)
  set_tests_properties(multihost_netns_ring8 PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS "integration;multihost")
  # 128 agent processes (ring_128, 240 steps; 43, 43, 42 per host namespace)
  # with the Discovery Server only (initial peers reach 32 participants per
  # host; the control is ring8's).
  add_test(NAME multihost_netns_ring128
    COMMAND ${CMAKE_COMMAND} -E env MODES=ds JOIN_TIMEOUT_S=120 RUN_TIMEOUT_S=600
      bash ${CMAKE_CURRENT_SOURCE_DIR}/netns_test.sh $<TARGET_FILE_DIR:uavsim-world>
      $<TARGET_FILE:uavsim> ${PROJECT_SOURCE_DIR} ring_128 ${UAVSIM_DOMAIN_MULTIHOST_NETNS_RING128}
      ${CMAKE_CURRENT_BINARY_DIR}/netns_ring128)
  set_tests_properties(multihost_netns_ring128 PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE
    LABELS "integration;multihost;swarm")
endif()

# docker/compose.yaml and docker/Dockerfile, without a container engine:
# `docker-compose config -q` and the swarm's structure, dockerfilelint and
# the stages, and the runtime packages against `ldd` of the built binaries.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(container_check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/container_check.py)
  add_test(NAME docker_compose_config COMMAND ${container_check} compose ${PROJECT_SOURCE_DIR})
  add_test(NAME docker_dockerfile_lint COMMAND ${container_check} dockerfile ${PROJECT_SOURCE_DIR})
  set_tests_properties(docker_compose_config docker_dockerfile_lint PROPERTIES TIMEOUT 60 LABELS docker)
  if(UAVSIM_BUILD_DDS AND TARGET uavsim)
    add_test(NAME docker_runtime_packages COMMAND ${container_check} runtime-packages ${PROJECT_SOURCE_DIR}
      $<TARGET_FILE:uavsim-world> $<TARGET_FILE:uavsim-agent> $<TARGET_FILE:uavsim-monitor> $<TARGET_FILE:uavsim>)
    set_tests_properties(docker_runtime_packages PROPERTIES TIMEOUT 60 LABELS docker)
  endif()
endif()

# `uavsim run --peers` / `--discovery-server` on this host: the children get
# the options (UDP only) and fly S2 to its golden hash (MULTIHOST_RUN_FORWARDING: D, D+1).
if(UAVSIM_BUILD_DDS AND TARGET uavsim)
  add_test(NAME multihost_run_forwarding
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_forwarding_test.sh $<TARGET_FILE:uavsim> $<TARGET_FILE_DIR:uavsim-world>
      ${PROJECT_SOURCE_DIR} ${UAVSIM_DOMAIN_MULTIHOST_RUN_FORWARDING}
      ${CMAKE_CURRENT_BINARY_DIR}/run_forwarding)
  set_tests_properties(multihost_run_forwarding PROPERTIES TIMEOUT 150 LABELS "integration;multihost")
endif()
