// At-rest earth pressure coefficient K0 after Jaky (docs/theory.md section 5).
#include "soil/k0.hpp"

#include <cmath>
#include <stdexcept>

#include "soil/soil_constants.hpp"

namespace aspi::soil {

double k0_jaky(double phi) {
  if (!(phi >= 0.0 && phi < 0.5 * pi)) {
    throw std::invalid_argument("k0_jaky: friction angle must lie in [0, pi/2) rad");
  }
  return 1.0 - std::sin(phi);
}

}  // namespace aspi::soil
