cmake_minimum_required(VERSION 3.25)
project(wheelsoil VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(WHEELSOIL_WERROR "Treat compiler warnings as errors" OFF)
option(WHEELSOIL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WHEELSOIL_BENCHMARKS "Build the Google Benchmark executable" ON)
option(WHEELSOIL_FUZZ "Build only the core library and the libFuzzer targets (clang; fuzz/)" OFF)

find_package(OpenMP REQUIRED)
find_package(fmt REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(CLI11 REQUIRED)

add_library(wheelsoil_warnings INTERFACE)
# -Wno-restrict: GCC 12 reports false positives on std::string concatenation (GCC bug 105329);
# GCC only (clang, for the fuzz build, does not know it). -Wno-pass-failed: clang (the fuzz build,
# with sanitizers) may decline to vectorise an `omp simd` loop and says so; the loop is right
# either way.
target_compile_options(wheelsoil_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict> $<$<CXX_COMPILER_ID:Clang>:-Wno-pass-failed>)
if(WHEELSOIL_WERROR)
  target_compile_options(wheelsoil_warnings INTERFACE -Werror)
endif()
if(WHEELSOIL_SANITIZE)
  target_compile_options(wheelsoil_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(wheelsoil_warnings INTERFACE -fsanitize=address,undefined)
endif()

configure_file(src/version.hpp.in ${CMAKE_BINARY_DIR}/generated/wheelsoil/version.hpp @ONLY)

file(GLOB_RECURSE WHEELSOIL_LIB_SOURCES CONFIGURE_DEPENDS
  src/parameters/*.cpp src/mesh/*.cpp src/material/*.cpp src/boundary/*.cpp src/solver/*.cpp
  src/wheel/*.cpp src/gear/*.cpp src/grid/*.cpp src/scenario/*.cpp src/output/*.cpp src/run/*.cpp)
# An object library, not a static one: every object is linked, so the parts that register
# themselves with static objects (src/parameters/component_registry.hpp) are never dropped.
add_library(wheelsoil_core OBJECT ${WHEELSOIL_LIB_SOURCES})
target_include_directories(wheelsoil_core PUBLIC src ${CMAKE_BINARY_DIR}/generated)
# No fused multiply-add contraction: the portable, AVX2 and AVX-512 clones of the kernels
# (src/platform/multiversion.hpp), and a build with -march=native, then round alike. No errno from
# sqrt and no floating-point traps (a vectorised loop evaluates both sides of a select; no part of
# the program reads errno or the exception flags, and the results are the same).
target_compile_options(wheelsoil_core PUBLIC -ffp-contract=off -fno-math-errno -fno-trapping-math)
target_link_libraries(wheelsoil_core PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json PkgConfig::TOMLPP
  PRIVATE wheelsoil_warnings)

# The fuzz build: the core library and the fuzz targets only (fuzz/CMakeLists.txt).
if(WHEELSOIL_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

file(GLOB WHEELSOIL_APP_SOURCES CONFIGURE_DEPENDS src/app/*.cpp)
add_executable(wheelsoil ${WHEELSOIL_APP_SOURCES})
target_link_libraries(wheelsoil PRIVATE wheelsoil_core CLI11::CLI11 wheelsoil_warnings)
target_compile_definitions(wheelsoil PRIVATE WHEELSOIL_SCRIPTS_DIR="${CMAKE_SOURCE_DIR}/scripts")

enable_testing()
find_package(GTest REQUIRED)
file(GLOB_RECURSE WHEELSOIL_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
add_executable(wheelsoil_tests ${WHEELSOIL_TEST_SOURCES})
target_link_libraries(wheelsoil_tests PRIVATE wheelsoil_core GTest::gtest_main wheelsoil_warnings)
target_include_directories(wheelsoil_tests PRIVATE tests/support)
target_compile_definitions(wheelsoil_tests PRIVATE
  WHEELSOIL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  WHEELSOIL_BINARY="$<TARGET_FILE:wheelsoil>")
include(GoogleTest)
gtest_discover_tests(wheelsoil_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2")
# VTK's own reader (ParaView's) reads the field snapshots of a run, raw and base64.
add_test(NAME VtkReader.ReadsTheSnapshotsOfARun
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/output/vtk_reads_snapshots.py $<TARGET_FILE:wheelsoil>)
# The firm base's table of docs/model.md 4.5 is what scripts/firm_base_study.py makes (six runs, 1 s).
add_test(NAME DocsNumbers.FirmBaseStudy
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/firm_base_study.py --check --program $<TARGET_FILE:wheelsoil>)
# The tables of the landing-gear and plastic-soil pages are what their study scripts make now (the
# release program; about 3 s and 7 s).
add_test(NAME DocsNumbers.StoredEnergyStudy
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/stored_energy_study.py --check --program $<TARGET_FILE:wheelsoil>)
add_test(NAME DocsNumbers.HourglassGearStudy
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/hourglass_gear_study.py --check --program $<TARGET_FILE:wheelsoil>)
add_test(NAME DocsNumbers.HourglassBookingStudy
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/hourglass_booking_study.py --check --program $<TARGET_FILE:wheelsoil>)
add_test(NAME DocsNumbers.GearStudy COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/check_study_tables.py gear)
add_test(NAME DocsNumbers.PlasticStudy COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/check_study_tables.py plastic)
add_test(NAME DocsNumbers.CompactingSoilStudy
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/check_study_tables.py compacting)
# The tables of docs/tandem.md (six tandem and single-tire landings, about a second).
add_test(NAME DocsNumbers.TandemStudy COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/check_study_tables.py tandem)
add_test(NAME DocsNumbers.LargeDeformationStudy
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/large_deformation_study.py --check --program $<TARGET_FILE:wheelsoil>)
add_test(NAME Report.UnitsAndKeyResults COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/output/test_report.py)

if(WHEELSOIL_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB WHEELSOIL_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
  add_executable(wheelsoil_bench ${WHEELSOIL_BENCH_SOURCES})
  target_link_libraries(wheelsoil_bench PRIVATE wheelsoil_core benchmark::benchmark wheelsoil_warnings)
endif()
