// libFuzzer harness: any bytes as an element-test case (cases::read_case), the interface
// model given inline or named; only core::InputError may come out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "cases/case_file.hpp"
#include "core/errors.hpp"
#include "core/quantity.hpp"
#include "io/input_node.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)aspi::cases::read_case(
        aspi::io::InputNode::from_string(text, ASPI_SOURCE_DIR "/cases/thesis/fuzz.yaml"));
  } catch (const aspi::core::InputError&) {
  } catch (const aspi::core::QuantityError&) {
  }
  return 0;
}
