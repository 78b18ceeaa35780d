# Unit test of dem_reference/'s own CMakeLists.txt: configured alone (a fresh cache in a folder of
# the build tree) it finds Eigen3, yaml-cpp, nlohmann_json and GSL and pulls in src/core and
# src/io itself, and builds the aspi-dem target (nothing else), which then answers --help.
# Run as `cmake -DSOURCE_DIR=... -DBINARY_DIR=... [-DLAUNCHER=ccache] -P` (tests/CMakeLists.txt).
foreach(_v SOURCE_DIR BINARY_DIR)
  if(NOT DEFINED ${_v})
    message(FATAL_ERROR "standalone_build_test: ${_v} is not set")
  endif()
endforeach()
# A fresh configure each time (the find logic is what is tested); the objects are kept, so a
# rerun compiles only what changed.
file(REMOVE ${BINARY_DIR}/CMakeCache.txt)
set(_launcher)
if(LAUNCHER)
  set(_launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER} -DCMAKE_C_COMPILER_LAUNCHER=${LAUNCHER})
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/dem_reference -B ${BINARY_DIR}
          -DCMAKE_BUILD_TYPE=Release ${_launcher}
  RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "cmake -S dem_reference failed (${_rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY_DIR} --target aspi-dem -j 2
                RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "cmake --build of dem_reference alone failed (${_rc})")
endif()
execute_process(COMMAND ${BINARY_DIR}/aspi-dem --help RESULT_VARIABLE _rc OUTPUT_VARIABLE _out)
if(NOT _rc EQUAL 0 OR NOT _out MATCHES "aspi-dem run CASE.yaml")
  message(FATAL_ERROR "the standalone aspi-dem --help gave ${_rc}:\n${_out}")
endif()
