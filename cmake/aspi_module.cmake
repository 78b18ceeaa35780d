# Helpers that declare one aspi module library and the per-label test executables beside it.

# aspi_module(NAME <name> [DEPS <targets...>] [PUBLIC_DEPS <targets...>])
# Builds aspi_<name> (alias aspi::<name>) from every .cpp in the current folder. Headers are
# included as "<module>/<file>.hpp" from src/ (found from this file, so that dem_reference/ built
# on its own gets the same include root). Only the listed dependencies are visible, so an
# include that docs/design.md forbids fails to compile.
set(ASPI_SRC_DIR ${CMAKE_CURRENT_LIST_DIR}/../src)
cmake_path(NORMAL_PATH ASPI_SRC_DIR)
function(aspi_module)
  cmake_parse_arguments(M "" "NAME" "DEPS;PUBLIC_DEPS" ${ARGN})
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  if(_src)
    add_library(aspi_${M_NAME} STATIC ${_src})
    target_include_directories(aspi_${M_NAME} PUBLIC $<BUILD_INTERFACE:${ASPI_SRC_DIR}>)
    target_link_libraries(aspi_${M_NAME} PUBLIC ${M_PUBLIC_DEPS} PRIVATE ${M_DEPS})
    target_compile_options(aspi_${M_NAME} PRIVATE -Wall -Wextra -Wpedantic)
  else()
    add_library(aspi_${M_NAME} INTERFACE)
    target_include_directories(aspi_${M_NAME} INTERFACE $<BUILD_INTERFACE:${ASPI_SRC_DIR}>)
    target_link_libraries(aspi_${M_NAME} INTERFACE ${M_PUBLIC_DEPS} ${M_DEPS})
  endif()
  add_library(aspi::${M_NAME} ALIAS aspi_${M_NAME})
endfunction()

# aspi_tests(DIR <folder under tests/> LIBS <targets...> [MAIN <target>])
# Test files are named by label: *_test.cpp (unit), *_verify.cpp (verify: closed form or an
# independent integrator), *_validate.cpp (validate: measured or DEM data). One executable per
# folder and label keeps process starts (PETSc/MPI cost ~0.5 s each) few. MAIN replaces the
# shared GoogleTest main (aspi_test_main), e.g. by one that initialises PETSc once per process;
# such an executable is one ctest entry (all its tests in one process) instead of one per test.
# ENV: environment entries ("NAME=value") of the folder's tests.
function(aspi_tests)
  cmake_parse_arguments(T "" "DIR;MAIN" "LIBS;ENV" ${ARGN})
  if(NOT T_MAIN)
    set(T_MAIN aspi_test_main)
  endif()
  string(REPLACE "/" "_" _stem ${T_DIR})
  foreach(_label unit verify validate)
    if(_label STREQUAL "unit")
      set(_pattern "*_test.cpp")
    else()
      set(_pattern "*_${_label}.cpp")
    endif()
    file(GLOB _files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${T_DIR}/${_pattern})
    if(_files)
      set(_exe test_${_stem}_${_label})
      add_executable(${_exe} ${_files})
      target_link_libraries(${_exe} PRIVATE ${T_LIBS} ${T_MAIN} GTest::gtest)
      target_compile_definitions(${_exe} PRIVATE
        ASPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ASPI_BINARY_DIR="${PROJECT_BINARY_DIR}")
      if(T_MAIN STREQUAL "aspi_test_main")
        gtest_discover_tests(${_exe} PROPERTIES LABELS ${_label} ENVIRONMENT "${T_ENV}"
                             DISCOVERY_TIMEOUT 60)
      else()
        add_test(NAME ${_exe} COMMAND ${_exe} --gtest_color=no)
        set_tests_properties(${_exe} PROPERTIES LABELS ${_label} TIMEOUT 900 ENVIRONMENT "${T_ENV}")
      endif()
    endif()
  endforeach()
endfunction()
