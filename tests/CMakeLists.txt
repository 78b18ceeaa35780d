# GoogleTest suite: folders mirror src/; file suffix gives the label (unit, verify, validate).
add_library(aspi_test_main STATIC support/test_main.cpp)
target_link_libraries(aspi_test_main PUBLIC GTest::gtest)
target_include_directories(aspi_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# PETSc tests: one PetscInitialize per process (each start costs ~0.5 s).
add_library(aspi_petsc_test_main STATIC support/petsc_test_main.cpp)
target_link_libraries(aspi_petsc_test_main PUBLIC GTest::gtest PkgConfig::PETSC MPI::MPI_C)
target_include_directories(aspi_petsc_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

aspi_tests(DIR core LIBS aspi::core)
aspi_tests(DIR io LIBS aspi::io)
aspi_tests(DIR soil LIBS aspi::soil aspi::drivers)
aspi_tests(DIR interface LIBS aspi::interface SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared)
aspi_tests(DIR guidelines LIBS aspi::guidelines)
aspi_tests(DIR drivers LIBS aspi::drivers aspi::cases)
aspi_tests(DIR cases LIBS aspi::cases)
aspi_tests(DIR calibration LIBS aspi::calibration aspi::cases)
aspi_tests(DIR uq LIBS aspi::uq)
aspi_tests(DIR report LIBS aspi::report MAIN aspi_petsc_test_main)
aspi_tests(DIR app LIBS aspi_app MAIN aspi_petsc_test_main)
aspi_tests(DIR pipeline LIBS aspi::pipeline MAIN aspi_petsc_test_main)
aspi_tests(DIR pipeline/results LIBS aspi::pipeline_results)
aspi_tests(DIR architecture LIBS aspi::core)
# Tests that run the aspi binary as separate processes: MPI ranks (mpiexec from FindMPI),
# interrupted and resumed runs.
# Under the asan preset, the aspi processes they start report OpenMPI's own leaks at exit:
# suppressed (lsan_mpi.supp), with the full unwinding that names those frames.
aspi_tests(DIR process LIBS nlohmann_json::nlohmann_json ENV
           "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/process/lsan_mpi.supp:fast_unwind_on_malloc=0")
target_compile_definitions(test_process_verify PRIVATE ASPI_MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(test_process_verify aspi)
# The installation test runs `cmake --install` of this build tree into a temporary prefix.
target_compile_definitions(test_process_unit PRIVATE ASPI_CMAKE_COMMAND="${CMAKE_COMMAND}")
add_dependencies(test_process_unit aspi aspi-dem)
if(TARGET aspi-dem)
  add_dependencies(test_process_verify aspi-dem)
endif()
if(TARGET aspi_dem)
  aspi_tests(DIR dem_reference LIBS aspi::dem)
  # dem_reference/ configured and built on its own (aspi-dem only; the compiler launcher of this
  # build, e.g. ccache, is passed on).
  add_test(NAME dem_reference_standalone_build
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DBINARY_DIR=${PROJECT_BINARY_DIR}/dem_reference_standalone
            -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/dem_reference/standalone_build_test.cmake)
  set_tests_properties(dem_reference_standalone_build PROPERTIES LABELS unit TIMEOUT 900
    PROCESSORS 2)
endif()
