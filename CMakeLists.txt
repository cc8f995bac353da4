cmake_minimum_required(VERSION 3.20)
project(wctgv VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WCTGV_WERROR "Treat warnings as errors" OFF)
option(WCTGV_BUILD_TESTS "Build the test suite" ON)
option(WCTGV_BUILD_BENCH "Build the benchmarks" ON)
# libFuzzer targets for the OpenFOAM parsers (tests/fuzz, run by scripts/fuzz): clang only, and the
# whole library is instrumented so that the fuzzer sees coverage inside it.
option(WCTGV_FUZZ "Build the libFuzzer targets (clang)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(WCTGV_WERROR)
  add_compile_options(-Werror)
endif()
if(WCTGV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "WCTGV_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)

# The template cases live in the source tree; the executable finds them through this path unless
# WCTGV_FOAMCASE_DIR overrides it at run time.
set(WCTGV_FOAMCASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/foamCase")

add_subdirectory(src)

if(WCTGV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WCTGV_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(WCTGV_BUILD_BENCH)
  add_subdirectory(bench)
endif()
