// libFuzzer harness: any bytes as an aspi-dem case (dem::read_case, read from a scratch file:
// direct shear, triaxial, pull-out); only a dem::CaseError may come out.
#include <cstddef>
#include <cstdint>

#include "dem/case_file.hpp"
#include "scratch_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = aspi::fuzz::scratch_file(data, size, "dem_case.yaml");
  try {
    (void)aspi::dem::read_case(file.string());
  } catch (const aspi::dem::CaseError&) {
  }
  return 0;
}
