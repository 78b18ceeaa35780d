// Named access to the fittable constants of a calibrated interface (get, set, dimension, unit).
#include "calibration/model_parameters.hpp"

#include <cmath>
#include <stdexcept>

#include "calibration/calibration_spec.hpp"

namespace aspi::calibration {

namespace dim = core::dim;

const std::vector<std::string>& fittable_parameters() {
  static const std::vector<std::string> names = {
      "delta_cs",   "n_b",     "n_d", "A_d",    "h_hat",   "band_thickness", "k_t",
      "k_n",        "c_alpha", "A_z", "c_zeta", "de_zeta", "psi_formed",     "kappa_int",
      "de_Gamma_s", "c_s",     "h_b", "t_b",    "c_int"};
  return names;
}

core::Dimension parameter_dimension(const std::string& name) {
  if (name == "delta_cs") return dim::angle;
  if (name == "band_thickness") return dim::length;
  if (name == "k_t" || name == "k_n") return dim::stiffness_per_area;
  if (name == "c_s" || name == "c_int") return dim::pressure;
  if (name == "c_alpha" || name == "c_zeta") return dim::inverse_length;
  for (const auto& n : fittable_parameters())
    if (n == name) return dim::dimensionless;
  throw std::invalid_argument("not a fittable parameter: " + name);
}

std::string parameter_unit(const std::string& name) {
  const core::Dimension d = parameter_dimension(name);
  if (d == dim::angle) return "deg";
  if (d == dim::length) return "mm";
  if (d == dim::stiffness_per_area) return "kPa/mm";
  if (d == dim::inverse_length) return "1/m";
  if (d == dim::pressure) return "kPa";
  return "";
}

double to_display_unit(const std::string& name, double si) {
  const core::Dimension d = parameter_dimension(name);
  if (d == dim::angle) return si * 180.0 / M_PI;
  if (d == dim::length) return si * 1e3;
  if (d == dim::stiffness_per_area) return si * 1e-6;  // Pa/m -> kPa/mm
  if (d == dim::pressure) return si * 1e-3;            // Pa -> kPa
  return si;
}

double get_parameter(const drivers::InterfaceDefinition& d, const std::string& name) {
  const interface::CnsInterfaceParameters& p = d.parameters;
  if (name == "delta_cs") return std::atan(p.M_c);
  if (name == "n_b") return p.n_b;
  if (name == "n_d") return p.n_d;
  if (name == "A_d") return p.A_d;
  if (name == "h_hat") return p.h * p.t_s;
  if (name == "band_thickness") return p.t_s;
  if (name == "k_t") return p.k_t;
  if (name == "k_n") return p.k_n;
  if (name == "c_alpha") return p.c_alpha;
  if (name == "A_z") return p.A_z;
  if (name == "c_zeta") return p.c_zeta;
  if (name == "de_zeta") return p.de_zeta;
  if (name == "psi_formed") return p.psi_formed;
  if (name == "kappa_int") return p.kappa_int;
  if (name == "de_Gamma_s") return p.de_Gamma_s;
  if (name == "h_b") return p.h_b;
  if (name == "t_b") return p.t_b;
  if (name == "c_s") return p.c_s;
  if (name == "c_int") return p.c_int;
  throw std::invalid_argument("not a fittable parameter: " + name);
}

void set_parameter(drivers::InterfaceDefinition& d, const std::string& name, double value) {
  interface::CnsInterfaceParameters& p = d.parameters;
  if (name == "delta_cs") {
    d.delta_cs = value;
    p.M_c = std::tan(value);
  } else if (name == "n_b") {
    p.n_b = value;
  } else if (name == "n_d") {
    p.n_d = value;
  } else if (name == "A_d") {
    p.A_d = value;
  } else if (name == "h_hat") {
    p.h = value / p.t_s;
  } else if (name == "band_thickness") {
    const double h_hat = p.h * p.t_s;  // h_hat is the constant; h follows t_s
    p.t_s = value;
    p.h = h_hat / value;
  } else if (name == "k_t") {
    p.k_t = value;
  } else if (name == "k_n") {
    p.k_n = value;
  } else if (name == "c_alpha") {
    p.c_alpha = value;
  } else if (name == "A_z") {
    p.A_z = value;
  } else if (name == "c_zeta") {
    p.c_zeta = value;
  } else if (name == "de_zeta") {
    p.de_zeta = value;
  } else if (name == "psi_formed") {
    p.psi_formed = value;
  } else if (name == "kappa_int") {
    p.kappa_int = value;
  } else if (name == "de_Gamma_s") {
    p.de_Gamma_s = value;  // the soil's critical_state.rise_with_desaturation, written with it
    d.soil.de_Gamma_s = value;
  } else if (name == "h_b") {
    p.h_b = value;
  } else if (name == "t_b") {
    p.t_b = value;
  } else if (name == "c_s") {
    p.c_s = value;
  } else if (name == "c_int") {
    p.c_int = value;
  } else {
    throw std::invalid_argument("not a fittable parameter: " + name);
  }
}

}  // namespace aspi::calibration
