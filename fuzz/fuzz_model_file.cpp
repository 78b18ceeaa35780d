// libFuzzer harness: any bytes as an interface model file (cases::read_interface_model: soil,
// interface, parameters); only a core::InputError or core::QuantityError may come out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "cases/model_file.hpp"
#include "core/errors.hpp"
#include "core/quantity.hpp"
#include "io/input_node.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)aspi::cases::read_interface_model(
        aspi::io::InputNode::from_string(text, ASPI_SOURCE_DIR "/models/interfaces/fuzz.yaml"));
  } catch (const aspi::core::InputError&) {
  } catch (const aspi::core::QuantityError&) {
  }
  return 0;
}
