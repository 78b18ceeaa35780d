// Test setup shared by the pendular-bridge checks: the suction constants of the DEM-calibrated
// pendular set (models/interfaces/fujian_sand_rough_dem_pendular.yaml, rounded).
#pragma once

#include "interface/cns_interface_parameters.hpp"

namespace aspi::interface::test {

/// `p` with the pendular set's retention curve (van Genuchten a 0.125 1/kPa, n 2.71), kappa_int
/// 0.70, de_Gamma_s 0.025 and bridges c_s 3 kPa, h_b 1.5, t_b 0.08.
inline CnsInterfaceParameters with_pendular_bridges(CnsInterfaceParameters p) {
  p.swrc = {0.125e-3, 2.71, 1.0 - 1.0 / 2.71};
  p.kappa_int = 0.70;
  p.de_Gamma_s = 0.025;
  p.c_s = 3.0e3;
  p.h_b = 1.5;
  p.t_b = 0.08;
  return p;
}

}  // namespace aspi::interface::test
