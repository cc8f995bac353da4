find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(wctgv_tests
  analytic/test_solution.cpp
  analytic/test_identities.cpp
  scene/test_fields.cpp
  scene/test_scales.cpp
  scene/test_sph_params.cpp
  core/test_process.cpp
  cli/test_errors_command.cpp
  cli/test_export_command.cpp
  cli/test_bad_input_matrix.cpp
  cli/test_init_command.cpp
  cli/test_interrupt.cpp
  cli/test_solution_command.cpp
  foam/test_case_check.cpp
  foam/test_case_reader.cpp
  foam/test_case_scene.cpp
  foam/test_case_writer.cpp
  foam/test_centre_probes.cpp
  foam/test_dictionary.cpp
  foam/test_field_reader.cpp
  foam/test_mesh.cpp
  foam/test_mesh_reader.cpp
  foam/test_scene_dict.cpp
  fuzz/fuzz_entry.cpp
  fuzz/test_fuzz_replay.cpp
  metrics/test_case_errors.cpp
  metrics/test_centre_history.cpp
  metrics/test_norm_table.cpp
  metrics/test_particle_errors.cpp
  metrics/test_particle_vorticity.cpp
  particles/test_writers.cpp
  particles/test_readers.cpp
  sph/test_pair_kernels.cpp
  sph/test_reproducibility.cpp
  sph/test_sph.cpp
  reference/test_spectral.cpp
  run/test_reference_cache.cpp
  run/test_runner.cpp
  run/test_particle_files.cpp
  run/test_external_runner.cpp
  study/test_builtin_docs.cpp
  study/test_expect.cpp
  study/test_lock.cpp
  study/test_spec.cpp
  study/test_study.cpp
)
target_include_directories(wctgv_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wctgv_tests PRIVATE wctgv_cli GTest::gtest_main)
target_compile_definitions(wctgv_tests PRIVATE WCTGV_EXECUTABLE="$<TARGET_FILE:wctgv>"
  WCTGV_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz" WCTGV_PARTICLES_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/particles/data"
  WCTGV_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
add_dependencies(wctgv_tests wctgv)
gtest_discover_tests(wctgv_tests DISCOVERY_TIMEOUT 60)

# Runs the real OpenFOAM binaries: a separate executable so it can be run alone (ctest -L openfoam).
add_executable(wctgv_openfoam_tests openfoam/test_openfoam_cases.cpp)
target_include_directories(wctgv_openfoam_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wctgv_openfoam_tests PRIVATE wctgv_core GTest::gtest_main)
gtest_discover_tests(wctgv_openfoam_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS openfoam TIMEOUT 300)

# The executable itself, as a user calls it.
add_test(NAME cli.solution.centre
  COMMAND wctgv solution --x 0.5 --y 0.5 --t 0 --mach 0.1 --reynolds 100)
set_tests_properties(cli.solution.centre PROPERTIES
  PASS_REGULAR_EXPRESSION "x,y,t,u,v,p,rho,omega\n0.5,0.5,0,[-0-9.e]+,[-0-9.e]+,0.500940789473684,1.00500940789474,")
# A bad flag: exit 2 (UsageError) and the one line naming it, not just any failure.
add_test(NAME cli.solution.bad_viscous
  COMMAND sh -c "\"$0\" solution --viscous Q 2>&1; echo \"exit $?\"" $<TARGET_FILE:wctgv>)
set_tests_properties(cli.solution.bad_viscous PROPERTIES PASS_REGULAR_EXPRESSION
  "^wctgv: error: --viscous: expected viscous form D, N or K, got 'Q'\nexit 2\n$")
add_test(NAME cli.exit_codes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/exit_codes.sh $<TARGET_FILE:wctgv>)
# Its part that runs OpenFOAM, under the label that `ctest -LE openfoam` leaves out.
add_test(NAME cli.exit_codes.openfoam
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/exit_codes.sh $<TARGET_FILE:wctgv> --openfoam)
set_tests_properties(cli.exit_codes.openfoam PROPERTIES LABELS openfoam)

# Verification cases (MFEM miniapp style): real solver runs with check flags.
add_test(NAME verification.sonicLiquidFoam.inviscid
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/verify-convergence --require-order U_L2=1.8
          --require-order p_L2=1.8 -- --mach 0.1 --reynolds inf --end-time 0.2 --write-interval 0.2)
# Viscous: against the analytic solution the errors stall at its O(Ma^2/Re) model error; against
# the spectral reference every norm converges (measured orders 2.00 U, 3.13 p, 2.00 omega, 2.01 ke).
add_test(NAME verification.sonicLiquidFoam.re100
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/verify-convergence --against spectral
          --require-order U_L2=1.8 --require-order p_L2=1.8 --require-order omega_L2=1.8
          --require-order ke_relerr=1.8 -- --mach 0.1 --reynolds 100 --end-time 0.2 --write-interval 0.2)
set_tests_properties(verification.sonicLiquidFoam.inviscid verification.sonicLiquidFoam.re100
  PROPERTIES LABELS "verification;openfoam" TIMEOUT 900
  ENVIRONMENT "WCTGV=$<TARGET_FILE:wctgv>")
add_test(NAME verification.sonicLiquidFoam.noise COMMAND ${PROJECT_SOURCE_DIR}/scripts/verify-noise
  --cells 64 --max-ratio 0.5)
set_tests_properties(verification.sonicLiquidFoam.noise PROPERTIES LABELS "verification;openfoam"
  TIMEOUT 900 ENVIRONMENT "WCTGV=$<TARGET_FILE:wctgv>")
# The benchmark's headline with the particle solver at its defaults, Mach 0.1, 64^2: measured
# noise 1.79e-3 (wc) against 7.73e-3 (classic), ratio 0.23 (docs/sph.md).
add_test(NAME verification.sph.noise COMMAND ${PROJECT_SOURCE_DIR}/scripts/verify-noise
  --solver sph --mach 0.1 --cells 64 --max-ratio 0.3)
set_tests_properties(verification.sph.noise PROPERTIES LABELS "verification;sph"
  TIMEOUT 900 ENVIRONMENT "WCTGV=$<TARGET_FILE:wctgv>")

# The Lagrangian SPH at its preset: a long inviscid run and the Re 100 convergence.
add_test(NAME verification.sph.lagrangian COMMAND ${PROJECT_SOURCE_DIR}/tests/sph/lagrangian_verification.sh)
set_tests_properties(verification.sph.lagrangian PROPERTIES LABELS "verification;sph"
  TIMEOUT 600 ENVIRONMENT "WCTGV=$<TARGET_FILE:wctgv>")

# A tiny study end to end: both solvers, the report, resume, the job list (issue 6).
add_test(NAME study.end_to_end
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study/study_end_to_end.sh $<TARGET_FILE:wctgv>)
set_tests_properties(study.end_to_end PROPERTIES LABELS "openfoam;study" TIMEOUT 600)
add_test(NAME cli.study.print_lists_builtins COMMAND wctgv study --print)
set_tests_properties(cli.study.print_lists_builtins PROPERTIES
  PASS_REGULAR_EXPRESSION "^built-in studies: convergence, default[a-z, -]* \\(wctgv study --print NAME shows one\\)\n$")

# The report on a synthetic study output (no solver runs): every figure and the findings in
# the html, the findings' sentences made from the numbers, their caveats and expected values;
# and on a real 24^2 study, the figures drawn from the per-step centre-pressure histories.
add_test(NAME study.report
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/study/test_report.py
          ${PROJECT_SOURCE_DIR}/scripts/report.py $<TARGET_FILE:wctgv>)
set_tests_properties(study.report PROPERTIES LABELS "openfoam;study" TIMEOUT 300)

# PySPH (Debian's python3-pysph), the first real external code, end to end: wctgv init and
# export, PySPH's own EDAC-TVF scheme on the state, wctgv errors --particles on its .hdf5 output,
# then the same measures recomputed by tests/external/independent_check.py (numpy and h5py, no
# wctgv code) and compared to 1%. Exit 77, shown as skipped, where PySPH or h5py is missing. The
# timeout covers PySPH's first run, which compiles its kernels into ~/.pysph (70 s cold, 24 s warm).
add_test(NAME external.pysph
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/external/pysph_end_to_end.sh $<TARGET_FILE:wctgv>)
set_tests_properties(external.pysph PROPERTIES LABELS external SKIP_RETURN_CODE 77 TIMEOUT 300)
