// Reads a case file (cases/*.yaml: a pull-out or direct-shear test) into a checked CaseDefinition.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "drivers/interface_definition.hpp"
#include "drivers/pullout_section_builder.hpp"
#include "drivers/shear_protocol.hpp"
#include "interface/normal_condition.hpp"
#include "io/input_node.hpp"

namespace aspi::cases {

/// What a case runs.
enum class CaseKind {
  pullout,       ///< pipe-section pull-out in the test box (docs/theory.md section 10)
  direct_shear,  ///< interface direct shear under CNL or CNS
};

/// Name of a case kind as written in the file ("pullout", "direct_shear").
const char* case_kind_name(CaseKind kind);

/// Default displacement increment (m).
inline constexpr double kDefaultStep = 1e-5;

/// Results measured in the test the case reproduces (optional; used by `aspi validate` and the
/// thesis closed form). Every field is SI.
struct MeasuredResults {
  std::optional<double> peak_resistance;        ///< T_1, peak axial resistance (N/m)
  std::optional<double> critical_displacement;  ///< Audibert-Nyman u_c of the test (m)
  std::optional<double> peak_displacement;      ///< displacement at the peak T_1 (m)
  std::optional<double> residual_resistance;    ///< resistance after the softening (N/m)
  std::optional<double> degradation_factor;     ///< T_u/T_1 (-)
  std::optional<double> post_cyclic_factor;     ///< T_p/T_1 (-)
  std::optional<double> settlement;             ///< pipe settlement at the end (m), down +
  std::optional<double> dgamma;   ///< apparent pipe unit weight minus soil unit weight (N/m^3)
  std::optional<double> psi_max;  ///< peak dilation angle the thesis used (rad)
  std::optional<double> degree_of_saturation;  ///< S_r measured after the test (-), in [0, 1]
  std::optional<double> peak_shear_stress;     ///< direct shear: peak tau (Pa)
  std::optional<double> peak_friction_angle;   ///< direct shear: atan(peak tau/sigma_n) (rad)
};

/// A case file, read and checked: everything a run needs, in SI.
struct CaseDefinition {
  std::filesystem::path file;  ///< the case file ("" when read from a string)
  std::string name;            ///< file stem, e.g. "pullout_rough_34"
  std::string title;
  CaseKind kind = CaseKind::pullout;
  drivers::InterfaceDefinition interface;  ///< the interface model (soil, surface, CNS constants)
  double suction = 0.0;             ///< matric suction s around the pipe / in the box (Pa), >= 0
  drivers::ShearProtocol protocol;  ///< displacement protocol (m)
  double step =
      kDefaultStep;  ///< nominal displacement increment (m), (0, 0.1 mm] (the schema's `step`)

  // --- pullout -------------------------------------------------------------------------------
  drivers::PipeGeometry pipe;  ///< diameter, wall, density, contents (SI)
  std::string ala_coating;     ///< ALA 2001 coating class for the guideline baseline ("" if none)
  double nominal_pressure = 0.0;  ///< sigma_c', net vertical pressure at the pipe centre (Pa)

  // --- direct_shear --------------------------------------------------------------------------
  double normal_stress = 0.0;  ///< initial net normal stress sigma_n0 (Pa), compression +
  interface::NormalCondition normal = interface::NormalCondition::cnl();

  MeasuredResults measured;
};

/// Reads a case from its root mapping. Checks (each a core::InputError at the offending key,
/// with file, line and column):
/// - unknown keys at every level (with a "did you mean"), missing required keys, units;
/// - pipe: diameter > 0, 0 < wall_thickness < diameter/2, density > 0, contents_weight >= 0;
/// - box.nominal_pressure > 0; suction >= 0, and > 0 only for a soil with a retention curve;
/// - protocol: displacements > 0; cycles an integer >= 0; a cyclic protocol with cycles > 0 needs
///   an amplitude > 0 and a total travel 4*A*cycles + post_cyclic_displacement of at most
///   the bound of protocol.displacement, 2 m ("more cycles than fit the displacement protocol"),
///   and the amplitude must be at least one step;
/// - step in (0, 0.1 mm];
/// - measured: positive resistances and displacements, factors > 0, psi_max in [0, 90) deg,
///   degree_of_saturation in [0, 1].
/// The interface (path or inline mapping) is read by read_interface_model, which checks its own
/// keys (friction angles below 90 deg, ...).
CaseDefinition read_case(const io::InputNode& root);

/// Loads and reads a case file (malformed YAML is an InputError with line and column).
CaseDefinition read_case_file(const std::filesystem::path& file);

}  // namespace aspi::cases
