find_package(benchmark REQUIRED)

add_executable(voxscope_core_bench load_bench.cpp)
target_link_libraries(voxscope_core_bench PRIVATE voxscope_core benchmark::benchmark)
target_compile_definitions(voxscope_core_bench PRIVATE VOXSCOPE_DATA_DIR="${VOXSCOPE_DATA_DIR}")
voxscope_warnings(voxscope_core_bench)
