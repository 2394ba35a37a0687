# The docker-compose swarm run for real (issue 14), in a ctest fixture:
# docker_swarm_setup starts an engine if none runs (root), makes the Debian
# base images and builds the image once; the swarm tests fly S3 with 3
# agents and ring_8 with 8 in containers; docker_swarm_teardown stops the
# daemon setup started. Every step is skipped (77) with the reason where no
# engine can be had. Domain ids are the compose file's, inside the
# containers' own network.
if(NOT (UAVSIM_BUILD_DDS AND TARGET uavsim))
  return()
endif()
set(docker_state ${CMAKE_CURRENT_BINARY_DIR}/engine)

add_test(NAME docker_swarm_setup
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/docker_env.sh setup ${PROJECT_SOURCE_DIR} ${docker_state})
# The image build runs apt-get and compiles uavsim: minutes (README). Run
# alone (RUN_SERIAL): it would starve the timing-sensitive tests beside it.
set_tests_properties(docker_swarm_setup PROPERTIES TIMEOUT 2400 SKIP_RETURN_CODE 77
  FIXTURES_SETUP docker_swarm RUN_SERIAL ON LABELS "docker;integration")

foreach(case "s3_concentric;3" "ring_8;8")
  list(GET case 0 scenario)
  list(GET case 1 agents)
  add_test(NAME docker_compose_swarm_${scenario}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/compose_swarm_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:uavsim>
      ${scenario} ${agents} ${CMAKE_CURRENT_BINARY_DIR}/swarm_${scenario})
  set_tests_properties(docker_compose_swarm_${scenario} PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77
    FIXTURES_REQUIRED docker_swarm RUN_SERIAL ON LABELS "docker;integration")
endforeach()

add_test(NAME docker_swarm_teardown
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/docker_env.sh teardown ${docker_state})
set_tests_properties(docker_swarm_teardown PROPERTIES TIMEOUT 60 FIXTURES_CLEANUP docker_swarm
  RUN_SERIAL ON LABELS docker)
