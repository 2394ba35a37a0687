# Interoperation with another DDS implementation (issue 14): Eclipse Cyclone
# DDS (Debian's cyclonedds-dev, cyclonedds-tools) reads a distributed run
# from types its own idlc generates from idl/uavsim.idl. DDS domains 116, 117.
find_package(CycloneDDS CONFIG QUIET)
find_program(UAVSIM_IDLC idlc)
find_package(Python3 COMPONENTS Interpreter)
if(NOT CycloneDDS_FOUND OR NOT UAVSIM_IDLC OR NOT Python3_Interpreter_FOUND)
  message(STATUS "Cyclone DDS (cyclonedds-dev, cyclonedds-tools) or python3 not found: "
                 "interop tests not built (scripts/install-deps.sh installs them)")
  return()
endif()
enable_language(C)

# @final on every struct: idlc warns about nothing, fastddsgen's output is
# unchanged by the annotations.
add_test(NAME interop_idl_final_annotations
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/idl_annotations_test.sh ${PROJECT_SOURCE_DIR}/idl/uavsim.idl
    ${UAVSIM_IDLC} ${FASTDDSGEN} ${CMAKE_CURRENT_BINARY_DIR}/idl_annotations)
set_tests_properties(interop_idl_final_annotations PROPERTIES TIMEOUT 60 LABELS interop)

# The C types and (de)serialisers of Cyclone's idlc, generated at build time.
set(cyclone_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/cyclone_gen)
add_custom_command(
  OUTPUT ${cyclone_gen_dir}/uavsim.c ${cyclone_gen_dir}/uavsim.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${cyclone_gen_dir}
  COMMAND ${UAVSIM_IDLC} -o ${cyclone_gen_dir} ${PROJECT_SOURCE_DIR}/idl/uavsim.idl
  DEPENDS ${PROJECT_SOURCE_DIR}/idl/uavsim.idl
  COMMENT "idlc uavsim.idl (Cyclone DDS)"
  VERBATIM
)
add_executable(cyclone_state_reader cyclone_state_reader.c ${cyclone_gen_dir}/uavsim.c)
set_target_properties(cyclone_state_reader PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
target_include_directories(cyclone_state_reader PRIVATE ${cyclone_gen_dir})
target_link_libraries(cyclone_state_reader PRIVATE CycloneDDS::ddsc)
set_source_files_properties(cyclone_state_reader.c PROPERTIES COMPILE_OPTIONS "-Wall;-Wextra;-Wpedantic")

# A distributed run read by Cyclone and compared with its record, sample by
# sample: S3 (3 agents) on domain 116, ring_8 (8 agents, 7 obstacles each)
# on 117. Fast DDS keeps its default transports (shared memory between its
# own processes, UDP to Cyclone).
if(TARGET uavsim)
  set(cyclone_domain 116)
  foreach(s s3_concentric ring_8)
    add_test(NAME interop_cyclone_reads_${s}
      COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cyclone_interop_test.sh $<TARGET_FILE_DIR:uavsim-world> $<TARGET_FILE:uavsim>
        $<TARGET_FILE:cyclone_state_reader> ${CMAKE_CURRENT_SOURCE_DIR}/compare_record.py
        ${PROJECT_SOURCE_DIR}/config/scenarios/${s}.yaml ${cyclone_domain}
        ${CMAKE_CURRENT_BINARY_DIR}/cyclone_${s})
    set_tests_properties(interop_cyclone_reads_${s} PROPERTIES TIMEOUT 180 LABELS "integration;interop")
    math(EXPR cyclone_domain "${cyclone_domain} + 1")
  endforeach()
endif()
