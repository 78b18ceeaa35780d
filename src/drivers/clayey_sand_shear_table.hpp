// The thesis's interface direct shear of the clayey sand on turned steel under suction: the
// measured peak shear strengths the model is validated against (docs/theory.md section 10).
#pragma once

#include <vector>

namespace aspi::drivers {

/// One cell of the table: a CNL interface direct shear of the clayey sand (CDG) on the turned
/// steel pipe surface (R_n 1.02) at a constant matric suction.
struct ClayeySandShearCell {
  double suction;               ///< matric suction s (Pa), >= 0
  double degree_of_saturation;  ///< S_r measured at that suction (-)
  double sigma_n;               ///< net normal stress (Pa), compression +
  double peak_tau;              ///< measured peak interface shear strength (Pa)
};

/// The 16 cells: suctions 0, 17.3, 50 and 70.2 kPa, each at net normal stresses 17, 34, 50 and
/// 100 kPa (the thesis, Chapter 6; docs/theory.md section 10), in that order.
const std::vector<ClayeySandShearCell>& clayey_sand_shear_table();

}  // namespace aspi::drivers
