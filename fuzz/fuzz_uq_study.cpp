// libFuzzer harness: any bytes as a probabilistic study (uq::read_study: the case, inputs, fields,
// sampling); only a core::InputError or core::QuantityError may come out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/errors.hpp"
#include "core/quantity.hpp"
#include "io/input_node.hpp"
#include "uq/study.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)aspi::uq::read_study(
        aspi::io::InputNode::from_string(text, ASPI_SOURCE_DIR "/cases/uq/fuzz.yaml"));
  } catch (const aspi::core::InputError&) {
  } catch (const aspi::core::QuantityError&) {
  }
  return 0;
}
