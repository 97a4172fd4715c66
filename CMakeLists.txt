# icetank — a numerical ice tank (re-design of Metrikin 2014).
# The folders are the pipeline of one time step: kernels -> collision -> solver -> fracture -> io,
# with scenarios/ assembling scenes and stepping them, apps/ the command line.
cmake_minimum_required(VERSION 3.18)
project(icetank VERSION 0.1.0 LANGUAGES C CXX)   # C is needed by find_package(HDF5 COMPONENTS C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)   # CGAL and the kernels want it
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ICETANK_DETERMINISTIC "Bit-identical results at any thread count (-ffp-contract=off, fixed reduction order)" ON)
option(ICETANK_BUILD_TESTS "Build the Catch2 test suites" ON)
option(ICETANK_BUILD_PERF "Build the benchmarks in perf/" ON)
option(ICETANK_WERROR "Treat warnings as errors" OFF)
# ICETANK_ASSERT and the World validation pass after every stage (kernels/assert.hpp), as in a Debug build but
# at any optimisation level; tools/sanitize.sh turns it on, so CI runs the Catch2 suites validated once.
option(ICETANK_VALIDATE "Kernel assertions and the per-stage World validation pass in any build type" OFF)
# Unity (jumbo) build of the libraries: batches of 8 sources share one parse of the Eigen, Kokkos, CGAL and
# HDF5 headers, about a third less compiler time for a clean build (what CI and a first build pay; perf/
# RESULTS.md). An edit recompiles its whole batch: -DICETANK_UNITY_BUILD=OFF for a day of small edits.
# Every file keeps its helpers distinct from its batch mates' (one shared helper, never two with one name).
option(ICETANK_UNITY_BUILD "Compile each library's sources in batches of 8 (faster clean builds)" ON)

include(cmake/IcetankDependencies.cmake)
include(cmake/IcetankWarnings.cmake)
include(cmake/IcetankSanitizers.cmake)

# Options every icetank target shares (determinism flags, include root).
add_library(icetank_options INTERFACE)
target_include_directories(icetank_options INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:include/icetank>)
target_compile_features(icetank_options INTERFACE cxx_std_17)
if(ICETANK_DETERMINISTIC)
  # Fused multiply-add contraction would differ between vectorised and scalar loop tails.
  target_compile_options(icetank_options INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-ffp-contract=off>)
  target_compile_definitions(icetank_options INTERFACE ICETANK_DETERMINISTIC=1)
endif()

if(ICETANK_VALIDATE)
  target_compile_definitions(icetank_options INTERFACE ICETANK_VALIDATE=1)
endif()

configure_file(cmake/build_info.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/icetank_build_info.hpp @ONLY)

add_subdirectory(kernels)
add_subdirectory(collision)
add_subdirectory(solver)
add_subdirectory(fracture)
add_subdirectory(io)
add_subdirectory(scenarios)
if(ICETANK_UNITY_BUILD)
  set_target_properties(icetank_kernels icetank_collision icetank_solver icetank_fracture icetank_io
                        icetank_scenarios icetank_bench_scenes icetank_sweep
                        PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
endif()
# Everything a program that embeds icetank links (the `icetank` command line, tests, perf, find_package users).
add_library(icetank_library INTERFACE)
target_link_libraries(icetank_library INTERFACE icetank_scenarios icetank_fracture icetank_solver icetank_collision
                      icetank_io icetank_kernels)
add_subdirectory(apps)
include(cmake/IcetankInstall.cmake)

if(ICETANK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ICETANK_BUILD_PERF)
  add_subdirectory(perf)
endif()
if(ICETANK_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
