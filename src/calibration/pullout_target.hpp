// Measured pull-out results (docs/theory.md section 10) as calibration targets: the fitted
// interface must also reproduce them in the case's own pipe-section pull-out.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "drivers/interface_definition.hpp"
#include "drivers/pullout_section_builder.hpp"

namespace aspi::calibration {

/// A pull-out case with a measured result (its `measured:` block), run with the candidate
/// interface in place of the case's own.
struct PulloutTarget {
  std::filesystem::path case_file;
  drivers::InterfaceDefinition interface;  ///< the case's own interface (not the one run)
  drivers::PulloutBox box;                 ///< the case's pipe, box, protocol and step
  /// "peak_resistance" (N/m), "peak_displacement" (m), "critical_displacement" (Audibert-Nyman
  /// u_c, m),
  /// "degradation_factor" or "post_cyclic_factor" (-)
  std::string quantity;
  double value = 0.0;   ///< the case's measured value (SI)
  double weight = 1.0;  ///< weight against one whole DEM curve [-]
};

/// The quantities a target may name, in the order the schema lists them.
const std::vector<std::string>& pullout_target_quantities();

/// A value of `quantity` as reports print it: kN/m for a resistance, mm for a displacement,
/// plain for a factor; and that unit ("kN/m", "mm" or "").
double pullout_display_value(const std::string& quantity, double si);
std::string pullout_display_unit(const std::string& quantity);

/// Runs the target's box with `interface` and returns its `quantity` (SI). Throws
/// std::runtime_error when the pull-out fails or does not define the quantity.
double model_pullout_value(const PulloutTarget& t, const drivers::InterfaceDefinition& interface);

}  // namespace aspi::calibration
