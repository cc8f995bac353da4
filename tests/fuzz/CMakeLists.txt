# The libFuzzer executables (WCTGV_FUZZ=ON only). The replay of their corpus and regressions is
# part of the normal test suite (tests/CMakeLists.txt), built with any compiler.
foreach(target foam_file field dictionary mesh particle_csv vtk_xml legacy_vtk)
  add_executable(fuzz_${target} fuzz_${target}.cpp fuzz_entry.cpp)
  target_link_libraries(fuzz_${target} PRIVATE wctgv_core)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
