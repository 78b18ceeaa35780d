// libFuzzer harness: any bytes as a calibration spec (cases::read_calibration_spec, read
// from a scratch file); only a core::InputError or core::QuantityError may come out.
#include <cstddef>
#include <cstdint>

#include "cases/calibration_spec_reader.hpp"
#include "core/errors.hpp"
#include "core/quantity.hpp"
#include "scratch_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = aspi::fuzz::scratch_file(data, size, "calibration.yaml");
  try {
    (void)aspi::cases::read_calibration_spec(file, ASPI_SOURCE_DIR "/dem_reference/results");
  } catch (const aspi::core::InputError&) {
  } catch (const aspi::core::QuantityError&) {
  }
  return 0;
}
