add_executable(core_bench core_bench.cpp)
target_link_libraries(core_bench PRIVATE uavsim_core uavsim_loader benchmark::benchmark uavsim_warnings)
target_compile_definitions(core_bench PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Collision diagnosis of dense encounters (issue 12, sixth round): bench/dense_diag.cpp says what it prints.
add_executable(dense_diag dense_diag.cpp)
target_link_libraries(dense_diag PRIVATE uavsim_core uavsim_loader uavsim_warnings)
