# libFuzzer targets (issue 7, part 6), built with clang in a build tree of
# their own because the main build uses g++.
#
# Included from the main build (tests/CMakeLists.txt): when clang++-14 and its
# libFuzzer runtime are installed, this directory is configured and built as
# an external project in <build>/fuzz with clang and
# -fsanitize=fuzzer,address,undefined, and ctest runs each target for a bounded
# time (UAVSIM_FUZZ_SECONDS, default 60) from the seed corpus in corpus/.
# Configured on its own (the external project), it builds the targets.

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  # --- the clang build of the fuzz targets --------------------------------
  cmake_minimum_required(VERSION 3.22)
  project(uavsim_fuzz LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  get_filename_component(UAVSIM_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
  find_program(UAVSIM_CCACHE ccache)
  if(UAVSIM_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${UAVSIM_CCACHE})
  endif()

  add_library(uavsim_warnings INTERFACE)  # the project's code, as in the main build
  target_compile_options(uavsim_warnings INTERFACE -Wall -Wextra)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(Boost 1.74 REQUIRED)
  find_package(yaml-cpp REQUIRED)
  find_package(fastcdr REQUIRED)
  find_package(fastrtps 2.9 REQUIRED)

  # Everything built here is instrumented: coverage for the fuzzer, ASan and
  # UBSan (any undefined behaviour aborts, so the fuzzer reports it).
  add_compile_options(-g -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  # core/, loader/ and idl/ name their includes from their project's root.
  include_directories(${UAVSIM_ROOT})
  add_subdirectory(${UAVSIM_ROOT}/core core)
  add_subdirectory(${UAVSIM_ROOT}/loader loader)
  add_subdirectory(${UAVSIM_ROOT}/idl idl)

  set(FUZZ_LINK -fsanitize=fuzzer,address,undefined)
  add_executable(fuzz_scenario_loader fuzz_scenario_loader.cpp)
  target_link_libraries(fuzz_scenario_loader PRIVATE uavsim_loader uavsim_core uavsim_warnings)
  target_link_options(fuzz_scenario_loader PRIVATE ${FUZZ_LINK})

  add_executable(fuzz_state_validation fuzz_state_validation.cpp
    ${UAVSIM_ROOT}/dds/validation.cpp ${UAVSIM_ROOT}/dds/conversions.cpp)
  target_link_libraries(fuzz_state_validation PRIVATE uavsim_idl uavsim_loader uavsim_core uavsim_warnings)
  target_link_options(fuzz_state_validation PRIVATE ${FUZZ_LINK})
  return()
endif()

# --- from the main build --------------------------------------------------
option(UAVSIM_FUZZ "Build the libFuzzer targets with clang and run them in ctest" ON)
set(UAVSIM_FUZZ_SECONDS 60 CACHE STRING "How long ctest runs each fuzz target")
if(NOT UAVSIM_FUZZ)
  return()
endif()

set(_fuzz_targets scenario_loader)
if(UAVSIM_BUILD_DDS)
  list(APPEND _fuzz_targets state_validation)
endif()

find_program(UAVSIM_FUZZ_CXX NAMES clang++-14)
set(_fuzz_runtime "")
if(UAVSIM_FUZZ_CXX)
  execute_process(COMMAND ${UAVSIM_FUZZ_CXX} -print-resource-dir OUTPUT_VARIABLE _clang_resource_dir
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  file(GLOB _fuzz_runtime "${_clang_resource_dir}/lib/linux/libclang_rt.fuzzer-*.a")
endif()

if(NOT UAVSIM_FUZZ_CXX OR NOT _fuzz_runtime)
  # Visible in ctest as skipped, not silently absent.
  message(WARNING "clang++-14 or libclang-rt-14-dev missing: the fuzz tests are skipped "
                  "(scripts/install-deps.sh installs them)")
  foreach(t IN LISTS _fuzz_targets)
    add_test(NAME fuzz.${t} COMMAND sh -c "echo 'clang++-14 / libclang-rt-14-dev not installed'; exit 77")
    set_tests_properties(fuzz.${t} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
  return()
endif()

include(ExternalProject)
set(_fuzz_build ${CMAKE_BINARY_DIR}/fuzz)
set(_fuzz_byproducts "")
set(_fuzz_target_names "")
foreach(t IN LISTS _fuzz_targets)
  list(APPEND _fuzz_byproducts ${_fuzz_build}/fuzz_${t})
  list(APPEND _fuzz_target_names fuzz_${t})
endforeach()
ExternalProject_Add(uavsim_fuzzers
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}
  BINARY_DIR ${_fuzz_build}
  CMAKE_ARGS -DCMAKE_CXX_COMPILER=${UAVSIM_FUZZ_CXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo
  BUILD_COMMAND ${CMAKE_COMMAND} --build ${_fuzz_build} --target ${_fuzz_target_names} -j 2
  BUILD_BYPRODUCTS ${_fuzz_byproducts}
  BUILD_ALWAYS ON
  INSTALL_COMMAND ""
  EXCLUDE_FROM_ALL OFF)

foreach(t IN LISTS _fuzz_targets)
  add_test(NAME fuzz.${t}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh ${_fuzz_build}/fuzz_${t}
            ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t} ${_fuzz_build}/run/${t} ${UAVSIM_FUZZ_SECONDS})
  # The run itself plus start-up, seed replay and a slow machine.
  math(EXPR _timeout "${UAVSIM_FUZZ_SECONDS} * 3 + 120")
  set_tests_properties(fuzz.${t} PROPERTIES TIMEOUT ${_timeout} LABELS fuzz)
endforeach()
