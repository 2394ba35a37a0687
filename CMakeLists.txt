cmake_minimum_required(VERSION 3.22)
project(uavsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(UAVSIM_BUILD_TESTS "Build the tests" ON)
option(UAVSIM_BUILD_BENCH "Build the benchmarks" ON)
option(UAVSIM_BUILD_DDS "Build the distributed processes (Fast DDS)" ON)

# Rebuilds are faster with ccache when it is installed; it is optional.
find_program(UAVSIM_CCACHE ccache)
if(UAVSIM_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${UAVSIM_CCACHE})
endif()

# Project-wide warnings; generated code gets its own target without them.
add_library(uavsim_warnings INTERFACE)
target_compile_options(uavsim_warnings INTERFACE -Wall -Wextra -Wpedantic)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)

# The software version and git revision, recorded in every run.
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE UAVSIM_GIT_REVISION
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT UAVSIM_GIT_REVISION)
  set(UAVSIM_GIT_REVISION "unknown")
endif()

add_subdirectory(core)
add_subdirectory(loader)
add_subdirectory(record)
if(UAVSIM_BUILD_DDS)
  find_package(fastcdr REQUIRED)
  find_package(fastrtps 2.9 REQUIRED)
  add_subdirectory(idl)
  add_subdirectory(dds)
  add_subdirectory(agent)
  add_subdirectory(world)
  add_subdirectory(monitor)
endif()
add_subdirectory(cli)

if(UAVSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(UAVSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
