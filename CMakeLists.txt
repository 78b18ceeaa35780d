# aspi: hybrid Winkler-interface simulator for buried pipelines (top-level build).
cmake_minimum_required(VERSION 3.25)
project(aspi VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(ASPI_BUILD_TESTS "Build the GoogleTest suite" ON)
# libFuzzer harnesses of the input readers (fuzz/, the `fuzz` preset, scripts/fuzz-readers).
option(ASPI_FUZZ "Build the libFuzzer harnesses (clang)" OFF)
# The DEM engine compiled for this machine's CPU (-march=native): about 15 % faster here, for
# benchmarks and long DEM runs on the machine that builds it. Its results differ from the default
# build's in the last bits, and a DEM amplifies that, so stored DEM curves come from the default.
option(ASPI_DEM_NATIVE "Compile the DEM engine with -march=native" OFF)

# --- dependencies (all from Debian 12; see scripts/install-deps) -----------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(GSL REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG QUIET)
# PETSc's pkg-config file lacks MPI: find MPI first and link it explicitly (also before SUNDIALS).
find_package(MPI REQUIRED COMPONENTS C)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc)
find_package(SUNDIALS 6 REQUIRED)

include(cmake/aspi_module.cmake)

# --- modules: one library target each; the dependency rule of docs/design.md is enforced by linking --
add_subdirectory(src/core)
add_subdirectory(src/io)
add_subdirectory(src/soil)
add_subdirectory(src/interface)
add_subdirectory(src/guidelines)
add_subdirectory(src/drivers)
add_subdirectory(src/pipeline)
add_subdirectory(src/pipeline/results)
add_subdirectory(src/uq)
# The DEM engine builds on its own; calibration runs its virtual tests.
add_subdirectory(dem_reference)
add_subdirectory(src/calibration)
add_subdirectory(src/cases)
add_subdirectory(src/report)
add_subdirectory(src/app)

# --- install: the two commands under bin/, their data under share/aspi ------------------------
# An installed aspi finds cases/, models/, docs/ and the stored DEM curves there, from its own
# location (src/app/data_root.hpp); ASPI_DATA overrides. tests/app/install_test.cpp checks it.
include(GNUInstallDirs)
install(TARGETS aspi aspi-dem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(ASPI_INSTALL_DATA ${CMAKE_INSTALL_DATADIR}/aspi)
install(DIRECTORY cases models docs DESTINATION ${ASPI_INSTALL_DATA})
install(DIRECTORY dem_reference/results/calibration dem_reference/results/calibration_studies
  DESTINATION ${ASPI_INSTALL_DATA}/dem_reference/results)
install(FILES README.md DESTINATION ${ASPI_INSTALL_DATA})
if(ASPI_FUZZ)
  add_subdirectory(fuzz)
endif()

if(ASPI_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
