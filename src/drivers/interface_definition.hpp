// A soil and a calibrated interface as the element tests and the pipeline take them (SI units).
#pragma once

#include <string>

#include "interface/cns_interface_parameters.hpp"

namespace aspi::drivers {

/// A soil as models/soils/*.yaml describes it (docs/theory.md section 10). SI units.
struct SoilProperties {
  std::string name;
  double d50 = 0.0;          ///< median particle size (m)
  double e_max = 0.0;        ///< loosest void ratio (-)
  double e_min = 0.0;        ///< densest void ratio (-)
  double e_0 = 0.0;          ///< placement void ratio (-), from relative density or given
  double unit_weight = 0.0;  ///< bulk unit weight of the placed soil (N/m^3)
  double phi_peak = 0.0;     ///< peak friction angle phi' (rad)
  double phi_cs = 0.0;       ///< critical-state friction angle (rad)
  double K0 = 0.0;           ///< at-rest coefficient (-), Jaky 1 - sin(phi_peak) unless given
  double K0_unsaturated_drop = 0.0;  ///< relative K0 reduction per unit (1 - S_r) (-)
  // Oztoprak & Bolton (2013) secant modulus at 10 % interface strain.
  double G_A = 126.0, G_m = 1.0;          ///< coefficient and stress exponent (-)
  double G_p_ref = 100e3, G_ref = 100e3;  ///< reference stress and modulus (Pa)
  double kappa_G = 1.0;                   ///< chi = S_r^kappa in the Bishop stress of G_u (-)
  interface::RetentionCurve retention;    ///< van Genuchten curve (a = 0: never unsaturated)
  double e_Gamma = 0.0, lambda_c = 0.0, xi = 0.7;  ///< critical state line of the band (-)
  double de_Gamma_s = 0.0;                         ///< CSL rise per unit (1 - S_r) (-)
};

/// A calibrated interface: the soil, the surface, and the CNS model constants with provenance.
struct InterfaceDefinition {
  std::string name;
  std::string surface;
  SoilProperties soil;
  double R_n = 0.0;              ///< normalised roughness R_max/d50 (-)
  double hardness_HRA = 0.0;     ///< surface hardness (HRA)
  double roughness_share = 0.0;  ///< r in [0, 1]: (f_R - f_R,min)/(f_R,max - f_R,min) (-)
  double delta_peak = 0.0, delta_cs = 0.0;  ///< interface friction angles (rad)
  double unloading_ratio = 1.0;             ///< unloading stiffness of the surroundings / 4G/D (-)
  interface::CnsInterfaceParameters parameters;
};

}  // namespace aspi::drivers
