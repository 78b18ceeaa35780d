// libFuzzer harness: any bytes as the content of an aspi-dem direct shear checkpoint, sealed by
// dem::write_checked_checkpoint and read back as aspi-dem run --resume reads it, then a few shear
// steps; only a refusal (std::runtime_error, std::invalid_argument) may come out.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "dem/case_file.hpp"
#include "dem/checkpoint_file.hpp"
#include "dem/direct_shear.hpp"
#include "scratch_file.hpp"

namespace {

const aspi::dem::DirectShearSpec& spec() {
  static const aspi::dem::DirectShearSpec s =
      aspi::dem::read_case(ASPI_SOURCE_DIR "/dem_reference/cases/shear_rough_reduced.yaml").shear;
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // ASPI_FUZZ_SEED=FILE: write the content of a real checkpoint (the consolidated specimen) to
  // FILE as the corpus seed, and stop.
  if (const char* seed = std::getenv("ASPI_FUZZ_SEED")) {
    aspi::dem::DirectShear ds(spec());
    ds.prepare();
    std::ostringstream body;
    ds.save(body);
    std::ofstream(seed, std::ios::binary) << body.str();
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = aspi::fuzz::scratch_file(nullptr, 0, "dem.ckpt");
  try {
    aspi::dem::write_checked_checkpoint(file,
                                        std::string(reinterpret_cast<const char*>(data), size));
    std::istringstream in(aspi::dem::read_checked_checkpoint(file));
    aspi::dem::DirectShear ds(spec());
    ds.load(in);
    ds.advance(3);
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
