// ALA 2001 and thesis closed-form baselines for pull-out cases (docs/theory.md section 5).
#include "report/guideline_baselines.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/constants.hpp"
#include "guidelines/ala2001_axial.hpp"
#include "guidelines/thesis_closed_form.hpp"
#include "soil/bolton_dilatancy.hpp"
#include "soil/roughness.hpp"
#include "soil/shear_modulus.hpp"
#include "soil/void_ratio.hpp"

namespace aspi::report {

namespace {

double required(const std::optional<double>& value, const cases::CaseDefinition& c,
                const std::string& key) {
  if (!value)
    throw std::invalid_argument(c.file.string() + ": the thesis closed form needs measured." + key);
  return *value;
}

/// Apparent pipe unit weight minus the soil's (N/m^3): pipe weight per length over pi D^2/4.
double computed_dgamma(const cases::CaseDefinition& c) {
  const double area = core::pi * c.pipe.D * c.pipe.D / 4.0;
  return c.pipe.weight() / area - c.interface.soil.unit_weight;
}

/// S_r used by the unsaturated closed form: measured if given, else the retention curve.
double closed_form_saturation(const cases::CaseDefinition& c) {
  if (c.measured.degree_of_saturation) return *c.measured.degree_of_saturation;
  return c.interface.soil.retention.degree_of_saturation(c.suction);
}

// The thesis's own interface parameters for its unsaturated closed form (docs/theory.md section 10,
// "Parameters used for the closed form"): the baseline is the thesis's method as published, not
// the closed form fed aspi's recalibrated strength envelope.
constexpr double kThesisCohesion = 10.8e3;                // c_int' (Pa)
constexpr double kThesisDelta = 24.8 * core::pi / 180.0;  // delta' (rad)
constexpr double kThesisKappaInt = 2.5;                   // chi_int = S_r^kappa_int

}  // namespace

bool in_unsaturated_set(const cases::CaseDefinition& c) {
  return c.interface.soil.retention.a > 0.0;
}

double ala2001_baseline_T(const cases::CaseDefinition& c) {
  if (c.ala_coating.empty())
    throw std::invalid_argument(c.file.string() + ": the ALA 2001 baseline needs pipe.ala_coating");
  guidelines::Ala2001AxialInput in{};
  in.D = c.pipe.D;
  in.sigma_c = c.nominal_pressure;
  in.K0 = c.interface.soil.K0;
  in.phi = c.interface.soil.phi_peak;
  in.f = guidelines::coating_factor(c.ala_coating);
  in.c_u = 0.0;
  return guidelines::ala2001_axial_T(in);
}

double thesis_baseline_T(const cases::CaseDefinition& c) {
  const drivers::SoilProperties& soil = c.interface.soil;
  const double sigma_i = 0.5 * (1.0 + soil.K0) * c.nominal_pressure;
  const double u_c = required(c.measured.critical_displacement, c, "critical_displacement");
  const double dgamma = c.measured.dgamma ? *c.measured.dgamma : computed_dgamma(c);
  if (!in_unsaturated_set(c)) {
    guidelines::ThesisDryInput in{};
    in.D = c.pipe.D;
    in.sigma_c = c.nominal_pressure;
    in.K0 = soil.K0;
    in.G = soil::oztoprak_bolton_G(soil.G_A, soil.G_m, soil.e_0, sigma_i, soil.G_p_ref, soil.G_ref);
    in.u_c = u_c;
    if (c.measured.psi_max) {
      in.psi_max = *c.measured.psi_max;
    } else {
      const double I_D = soil::relative_density_from_void_ratio(soil.e_0, soil.e_max, soil.e_min);
      in.psi_max = soil::bolton_psi_max(I_D, sigma_i, sigma_i);
    }
    in.dgamma = dgamma;
    in.f_R = soil::roughness_factor(
        soil::effective_roughness(c.interface.R_n, c.interface.hardness_HRA));
    in.phi = soil.phi_peak;
    return guidelines::thesis_dry_terms(in).T;
  }
  const double S_r = closed_form_saturation(c);
  guidelines::ThesisUnsaturatedInput in{};
  in.D = c.pipe.D;
  in.sigma_c_net = c.nominal_pressure;
  in.K0 = soil.K0;
  in.c_int = kThesisCohesion;
  in.chi_int = std::pow(S_r, kThesisKappaInt);
  in.s = c.suction;
  in.G_u = soil::unsaturated_G(soil.G_A, soil.G_m, soil.e_0, sigma_i, c.suction,
                               std::pow(S_r, soil.kappa_G), soil.G_p_ref, soil.G_ref);
  in.u_c = u_c;
  in.psi_max_u = required(c.measured.psi_max, c, "psi_max");
  in.dgamma = required(c.measured.dgamma, c, "dgamma");
  in.delta = kThesisDelta;
  return guidelines::thesis_unsaturated_terms(in).T;
}

}  // namespace aspi::report
