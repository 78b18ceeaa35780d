// Van Genuchten soil-water retention curve S_r(s) and its inverse (docs/theory.md section 1).
#pragma once

namespace aspi::soil {

/// Van Genuchten (1980) soil-water retention curve S_r = [1 + (a*s)^n]^(-m).
/// Matric suction s is the pore-air minus pore-water pressure, positive when the water is in
/// tension. With m = 1 - 1/n it is the Mualem-restricted form.
struct VanGenuchten {
  double a;  ///< inverse of the air-entry-like pressure scale [1/Pa], > 0
  double n;  ///< pore-size distribution exponent [-], > 0 (> 1 for the Mualem form)
  double m;  ///< shape exponent [-], > 0

  /// Degree of saturation S_r [-] in (0, 1] at matric suction s [Pa], s >= 0 (S_r(0) = 1).
  /// @throws std::invalid_argument for s < 0 or non-positive parameters
  double degree_of_saturation(double s) const;

  /// Matric suction s [Pa], >= 0, at degree of saturation S_r [-] in (0, 1] (inverse curve).
  /// @throws std::invalid_argument for S_r outside (0, 1] or non-positive parameters
  double suction(double S_r) const;

  /// Throws std::invalid_argument unless a, n and m are finite and > 0.
  void validate() const;
};

}  // namespace aspi::soil
