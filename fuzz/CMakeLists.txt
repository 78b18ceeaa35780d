# fuzz: libFuzzer harnesses for the input readers, built only with -DASPI_FUZZ=ON (the `fuzz`
# preset: clang, -fsanitize=fuzzer-no-link,address,undefined); never in the default build or the
# suite. scripts/fuzz-readers runs them for a budget of executions or seconds.
set(_fuzz_targets
  quantity=aspi::core
  input_node=aspi::io
  element_case=aspi::cases
  model_file=aspi::cases
  pipeline_case=aspi::cases
  uq_study=aspi::uq
  calibration_spec=aspi::cases
  dem_case=aspi::dem
  dem_checkpoint=aspi::dem
  pipeline_checkpoint=aspi::pipeline)
foreach(_entry IN LISTS _fuzz_targets)
  string(REPLACE "=" ";" _parts "${_entry}")
  list(GET _parts 0 _target)
  list(GET _parts 1 _library)
  add_executable(fuzz_${_target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${_target}.cpp)
  target_link_libraries(fuzz_${_target} PRIVATE ${_library})
  target_link_options(fuzz_${_target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${_target} PRIVATE ASPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(fuzz_${_target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
