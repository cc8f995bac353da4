# Micro-benchmarks (google-benchmark): speed goals live here, never in timed tests.
find_package(benchmark REQUIRED)
add_executable(wctgv_bench bench_pair_kernel.cpp bench_particle_readers.cpp bench_reference.cpp)
target_link_libraries(wctgv_bench PRIVATE wctgv_core benchmark::benchmark)
