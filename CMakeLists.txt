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
# The Python module (pybind11, docs/python.md). Not with the sanitizers: a module of an ASan build
# would need the sanitizer's runtime preloaded into the interpreter.
if(WHEELSOIL_SANITIZE OR WHEELSOIL_FUZZ)
  set(WHEELSOIL_PYTHON_DEFAULT OFF)
else()
  set(WHEELSOIL_PYTHON_DEFAULT ON)
endif()
option(WHEELSOIL_PYTHON "Build the Python module wheelsoil (pybind11)" ${WHEELSOIL_PYTHON_DEFAULT})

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
  src/wheel/*.cpp src/gear/*.cpp src/grid/*.cpp src/scenario/*.cpp src/output/*.cpp src/run/*.cpp
  src/study/*.cpp)
# An object library, not a static one: every object is linked, so the parts that register
# themselves with static objects (src/parameters/component_registry.hpp) are never dropped.
add_library(wheelsoil_core OBJECT ${WHEELSOIL_LIB_SOURCES})
target_include_directories(wheelsoil_core PUBLIC src ${CMAKE_BINARY_DIR}/generated)
# No fused multiply-add contraction: the portable, AVX2 and AVX-512 clones of the kernels
# (src/platform/multiversion.hpp), and a build with -march=native, then round alike. No errno from
# sqrt and no floating-point traps (a vectorised loop evaluates both sides of a select; no part of
# the program reads errno or the exception flags, and the results are the same).
target_compile_options(wheelsoil_core PUBLIC -ffp-contract=off -fno-math-errno -fno-trapping-math)
# Position-independent, for the Python module; without semantic interposition the calls inside the
# library stay direct, as in a program.
if(WHEELSOIL_PYTHON)
  set_target_properties(wheelsoil_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(wheelsoil_core PRIVATE -fno-semantic-interposition)
endif()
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
if(WHEELSOIL_PYTHON)
  set(Python3_EXECUTABLE /usr/bin/python3)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
  # Debian's python3 looks in PREFIX/lib/python3.X/dist-packages for PREFIX /usr/local (and /usr).
  set(WHEELSOIL_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
      CACHE STRING "Where `make install` puts the Python module, relative to the prefix")
endif()
target_compile_definitions(wheelsoil PRIVATE WHEELSOIL_SCRIPTS_DIR="${CMAKE_SOURCE_DIR}/scripts"
  WHEELSOIL_PYTHON_DIR="${CMAKE_BINARY_DIR}/python" WHEELSOIL_PYTHON_INSTALL_DIR="${WHEELSOIL_PYTHON_INSTALL_DIR}")
include(GNUInstallDirs)
install(TARGETS wheelsoil RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The plot scripts the program runs (app/script_launcher.hpp finds them beside an installed bin/).
install(FILES scripts/plot_run.py scripts/plot_grid.py scripts/plot_sweep.py
  DESTINATION ${CMAKE_INSTALL_DATADIR}/wheelsoil/scripts)

# The Python module: build/<preset>/python/wheelsoil/ holds the compiled _wheelsoil and the
# package's Python files, so that PYTHONPATH=build/release/python finds `import wheelsoil`.
if(WHEELSOIL_PYTHON)
  file(GLOB WHEELSOIL_PYTHON_SOURCES CONFIGURE_DEPENDS src/python/*.cpp)
  pybind11_add_module(wheelsoil_python MODULE NO_EXTRAS ${WHEELSOIL_PYTHON_SOURCES})
  target_link_libraries(wheelsoil_python PRIVATE wheelsoil_core wheelsoil_warnings)
  set(WHEELSOIL_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/wheelsoil)
  set_target_properties(wheelsoil_python PROPERTIES OUTPUT_NAME _wheelsoil LIBRARY_OUTPUT_DIRECTORY ${WHEELSOIL_PACKAGE_DIR})
  file(GLOB WHEELSOIL_PACKAGE_FILES CONFIGURE_DEPENDS python/wheelsoil/*.py)
  set(WHEELSOIL_PACKAGE_COPIES)
  foreach(source ${WHEELSOIL_PACKAGE_FILES})
    get_filename_component(name ${source} NAME)
    add_custom_command(OUTPUT ${WHEELSOIL_PACKAGE_DIR}/${name}
      COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${WHEELSOIL_PACKAGE_DIR}/${name}
      DEPENDS ${source})
    list(APPEND WHEELSOIL_PACKAGE_COPIES ${WHEELSOIL_PACKAGE_DIR}/${name})
  endforeach()
  # Where the module finds the program (for its figures) and the plot scripts: the build tree's, and
  # for `make install` the installed ones.
  set(WHEELSOIL_PATHS_PROGRAM $<TARGET_FILE:wheelsoil>)
  set(WHEELSOIL_PATHS_SCRIPTS ${CMAKE_SOURCE_DIR}/scripts)
  set(WHEELSOIL_PATHS_HEADER "# Generated by CMake: where this module's program and plot scripts are.")
  file(GENERATE OUTPUT ${WHEELSOIL_PACKAGE_DIR}/_paths.py CONTENT
    "${WHEELSOIL_PATHS_HEADER}\nPROGRAM = \"${WHEELSOIL_PATHS_PROGRAM}\"\nSCRIPTS = \"${WHEELSOIL_PATHS_SCRIPTS}\"\n")
  add_custom_target(wheelsoil_python_package ALL DEPENDS ${WHEELSOIL_PACKAGE_COPIES})
  add_dependencies(wheelsoil_python wheelsoil_python_package)
  install(TARGETS wheelsoil_python LIBRARY DESTINATION ${WHEELSOIL_PYTHON_INSTALL_DIR}/wheelsoil)
  install(FILES ${WHEELSOIL_PACKAGE_FILES} DESTINATION ${WHEELSOIL_PYTHON_INSTALL_DIR}/wheelsoil)
  # The installed module's _paths.py names the prefix of this installation (`--prefix` included),
  # so it is written when installing.
  install(CODE "
    set(prefix \"\${CMAKE_INSTALL_PREFIX}\")
    file(WRITE \"\$ENV{DESTDIR}\${prefix}/${WHEELSOIL_PYTHON_INSTALL_DIR}/wheelsoil/_paths.py\"
      \"${WHEELSOIL_PATHS_HEADER}\\nPROGRAM = \\\"\${prefix}/${CMAKE_INSTALL_BINDIR}/wheelsoil\\\"\\nSCRIPTS = \\\"\${prefix}/${CMAKE_INSTALL_DATADIR}/wheelsoil/scripts\\\"\\n\")
    message(STATUS \"Installing: \$ENV{DESTDIR}\${prefix}/${WHEELSOIL_PYTHON_INSTALL_DIR}/wheelsoil/_paths.py\")")
endif()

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
# The tables of docs/ground-roll.md (six 100 m ground rolls on the grid refined twice, minutes): the
# slower tier, `make test-long` (label "long").
add_test(NAME DocsNumbers.GroundRollStudy COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/check_study_tables.py ground-roll)
set_tests_properties(DocsNumbers.GroundRollStudy PROPERTIES LABELS long)
# The tables of docs/tandem.md (six tandem and single-tire landings, about a second).
add_test(NAME DocsNumbers.TandemStudy COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/check_study_tables.py tandem)
add_test(NAME DocsNumbers.LargeDeformationStudy
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/large_deformation_study.py --check --program $<TARGET_FILE:wheelsoil>)
add_test(NAME Report.UnitsAndKeyResults COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/output/test_report.py)
# The Python API (tests/python, pytest): its round trips and errors against the command line, and
# its parameter studies on local processes and on a Dask LocalCluster of two workers.
if(WHEELSOIL_PYTHON)
  foreach(suite api study examples)
    add_test(NAME Python.${suite}
      COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python/test_${suite}.py)
    set_tests_properties(Python.${suite} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;WHEELSOIL_PROGRAM=$<TARGET_FILE:wheelsoil>;OMP_NUM_THREADS=2")
  endforeach()
endif()

if(WHEELSOIL_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB WHEELSOIL_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
  add_executable(wheelsoil_bench ${WHEELSOIL_BENCH_SOURCES})
  target_link_libraries(wheelsoil_bench PRIVATE wheelsoil_core benchmark::benchmark wheelsoil_warnings)
  target_compile_definitions(wheelsoil_bench PRIVATE WHEELSOIL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
