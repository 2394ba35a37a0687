add_executable(core_bench core_bench.cpp)
target_link_libraries(core_bench PRIVATE uavsim_core uavsim_loader benchmark::benchmark uavsim_warnings)
target_compile_definitions(core_bench PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
