# Micro-benchmarks (google-benchmark): speed goals live here, never in timed tests.
find_package(benchmark REQUIRED)
add_executable(wctgv_bench bench_pair_kernel.cpp bench_particle_readers.cpp bench_reference.cpp)
target_link_libraries(wctgv_bench PRIVATE wctgv_core benchmark::benchmark)

# The SPH scheme's stability measurements (docs/sph.md, issue 23): not a speed benchmark.
add_executable(wctgv_sph_stability sph_stability.cpp)
target_link_libraries(wctgv_sph_stability PRIVATE wctgv_core)
