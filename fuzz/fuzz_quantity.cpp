// libFuzzer harness: any bytes through the unit parser (core::parse_quantity) for a few
// dimensions; only core::QuantityError may come out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/dimension.hpp"
#include "core/quantity.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace dim = aspi::core::dim;
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const aspi::core::Dimension& d :
       {dim::length, dim::pressure, dim::density, dim::angle, dim::temperature_difference}) {
    try {
      (void)aspi::core::parse_quantity(text, d);
    } catch (const aspi::core::QuantityError&) {
    }
  }
  return 0;
}
