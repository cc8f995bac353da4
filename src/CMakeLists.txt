add_library(wctgv_core
  analytic/wctgv_solution.cpp
  core/fs.cpp
  core/interrupt.cpp
  core/process.cpp
  foam/case_check.cpp
  foam/case_reader.cpp
  foam/case_scene.cpp
  foam/case_writer.cpp
  foam/centre_probes.cpp
  foam/dictionary.cpp
  foam/field_reader.cpp
  foam/field_writer.cpp
  foam/foam_file.cpp
  foam/format.cpp
  foam/mesh.cpp
  foam/mesh_geometry.cpp
  foam/mesh_reader.cpp
  foam/output_file.cpp
  foam/scene_dict.cpp
  metrics/case_errors.cpp
  metrics/centre_history.cpp
  metrics/centre_spectrum.cpp
  metrics/convergence.cpp
  metrics/error_table.cpp
  metrics/exact.cpp
  metrics/fv_mesh.cpp
  metrics/norm_table.cpp
  metrics/norms.cpp
  metrics/particle_errors.cpp
  metrics/particle_vorticity.cpp
  particles/csv_reader.cpp
  particles/fields.cpp
  particles/hdf5_reader.cpp
  particles/readers.cpp
  particles/series.cpp
  particles/legacy_vtk_reader.cpp
  particles/pvd_reader.cpp
  particles/vtk_binary.cpp
  particles/vtk_values.cpp
  particles/vtk_xml_reader.cpp
  particles/xml_scanner.cpp
  particles/initial_state.cpp
  particles/writers.cpp
  reference/spectral.cpp
  run/external_runner.cpp
  run/openfoam_runner.cpp
  run/particle_files.cpp
  run/record.cpp
  run/reference.cpp
  run/runners.cpp
  run/sph_runner.cpp
  run/spectral_runner.cpp
  scene/external_params.cpp
  scene/openfoam.cpp
  scene/particle_format.cpp
  scene/scales.cpp
  scene/scene.cpp
  scene/sph_params.cpp
  sph/cell_list.cpp
  sph/neighbour_list.cpp
  sph/pair_kernels.cpp
  sph/pair_kernels_avx512.cpp
  sph/pair_kernels_avx2.cpp
  sph/pair_kernels_generic.cpp
  sph/output.cpp
  sph/reference_engine.cpp
  sph/solver.cpp
  sph/stage.cpp
  sph/vector_engine.cpp
  study/builtin.cpp
  study/directory.cpp
  study/expect.cpp
  study/jobs.cpp
  study/lock.cpp
  study/report.cpp
  study/results.cpp
  study/spec.cpp
)
# One source, three instruction sets; pair_kernels.cpp picks one at run time (x86-64 only).
# -fno-math-errno: with errno, sqrt() is a possible library call that GCC will not vectorise, so
# every pair loop stayed scalar; the kernels never take the root of a negative, and IEEE sqrt
# gives the same bits either way.
set_source_files_properties(sph/pair_kernels_avx512.cpp PROPERTIES COMPILE_OPTIONS
                            "-mavx512f;-mavx512dq;-mavx512vl;-mavx2;-mfma;-fno-math-errno")
set_source_files_properties(sph/pair_kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS
                            "-mavx2;-mfma;-fno-math-errno")
set_source_files_properties(sph/pair_kernels_generic.cpp PROPERTIES COMPILE_OPTIONS
                            "-fno-math-errno")
target_include_directories(wctgv_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
# H5Part and PySPH's .hdf5 files (particles/): HDF5's own C API, serial, through pkg-config
# (FindHDF5 would need the C language enabled only to probe it).
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
target_link_libraries(wctgv_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX ZLIB::ZLIB
                      nlohmann_json::nlohmann_json PkgConfig::FFTW3 PkgConfig::HDF5)
target_compile_definitions(wctgv_core PUBLIC WCTGV_FOAMCASE_DIR="${WCTGV_FOAMCASE_DIR}")

# `wctgv report` runs scripts/report.py from the source tree unless WCTGV_SCRIPTS_DIR says where.
target_compile_definitions(wctgv_core PRIVATE WCTGV_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
# The `external` runner's {examples} placeholder: examples/ of the source tree unless
# WCTGV_EXAMPLES_DIR says where.
target_compile_definitions(wctgv_core PRIVATE WCTGV_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
# The report's figure names, from the one list the report itself reads (figures.txt: "name title"
# lines): study/spec.cpp checks a spec's `figures` against them.
set(WCTGV_FIGURES_FILE "${PROJECT_SOURCE_DIR}/scripts/wctgv_report/figures/figures.txt")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${WCTGV_FIGURES_FILE}")
file(STRINGS "${WCTGV_FIGURES_FILE}" figureLines REGEX "^[A-Za-z]")
set(figureNames "")
foreach(line IN LISTS figureLines)
  string(REGEX REPLACE " .*" "" name "${line}")
  list(APPEND figureNames "\"${name}\"")
endforeach()
list(JOIN figureNames "," figureNames)
set_source_files_properties(study/spec.cpp PROPERTIES COMPILE_DEFINITIONS
  "WCTGV_FIGURE_NAMES=${figureNames}")

# The subcommands, as a library so that tests drive them without a process.
add_library(wctgv_cli
  cli/common.cpp
  cli/errors.cpp
  cli/errors_cases.cpp
  cli/errors_convergence.cpp
  cli/errors_particles.cpp
  cli/export.cpp
  cli/init.cpp
  cli/reference.cpp
  cli/solution.cpp
  cli/sph.cpp
  cli/report.cpp
  cli/study.cpp
)
target_link_libraries(wctgv_cli PUBLIC wctgv_core CLI11::CLI11)

add_executable(wctgv cli/main.cpp)
target_link_libraries(wctgv PRIVATE wctgv_cli)
