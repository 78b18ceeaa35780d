# fuzz: libFuzzer harnesses for the input readers, built only with -DASPI_FUZZ=ON (the `fuzz`
# preset: clang, -fsanitize=fuzzer-no-link,address,undefined); never in the default build or the
# suite. scripts/fuzz-readers runs them for a time budget.
foreach(_target input_node quantity element_case)
  add_executable(fuzz_${_target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${_target}.cpp)
  target_link_options(fuzz_${_target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${_target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
target_link_libraries(fuzz_input_node PRIVATE aspi::io)
target_link_libraries(fuzz_quantity PRIVATE aspi::core)
target_link_libraries(fuzz_element_case PRIVATE aspi::cases)
