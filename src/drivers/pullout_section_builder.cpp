// Pull-out section setup: initial pressures, cavity stiffness 4G/D and ALA vertical springs.
#include "drivers/pullout_section_builder.hpp"

#include <cmath>

#include "core/constants.hpp"
#include "guidelines/ala2001_transverse.hpp"
#include "soil/shear_modulus.hpp"

namespace aspi::drivers {

double PipeGeometry::weight() const {
  const double d_in = D - 2.0 * wall;
  return core::pi * (D * D - d_in * d_in) / 4.0 * density * core::g + contents_weight;
}

interface::PipeSectionSetup build_pullout_section(const InterfaceDefinition& model,
                                                  const PipeGeometry& pipe, double sigma_c,
                                                  double suction) {
  const SoilProperties& soil = model.soil;
  interface::PipeSectionSetup s;
  s.D = pipe.D;
  s.weight = pipe.weight();
  s.sigma_c = sigma_c;
  const double S_r = soil.retention.degree_of_saturation(suction);
  s.K0 = soil.K0 * (1.0 - soil.K0_unsaturated_drop * (1.0 - S_r));
  s.external.suction = suction;
  // Cavity (cylinder expansion) stiffness k_n = 4G/D, G at the mean initial contact stress.
  const double sigma_i = 0.5 * (1.0 + s.K0) * sigma_c;
  const double chi = std::pow(S_r, soil.kappa_G);
  const double G = soil::unsaturated_G(soil.G_A, soil.G_m, soil.e_0, sigma_i, suction, chi,
                                       soil.G_p_ref, soil.G_ref);
  s.k_cns = 4.0 * G / pipe.D;
  s.unloading_ratio = model.unloading_ratio;
  // Vertical springs (ALA 2001 Appendix B) at the cover that gives the nominal pressure.
  guidelines::Ala2001TransverseInput ala{};
  ala.D = pipe.D;
  ala.H = sigma_c / soil.unit_weight;
  ala.gamma = soil.unit_weight;
  ala.phi = std::min(soil.phi_peak, 45.0 * core::pi / 180.0);
  ala.c = 0.0;
  s.vertical.Q_bearing = guidelines::ala2001_bearing_Q_d(ala);
  s.vertical.dz_bearing =
      guidelines::ala2001_bearing_yield_displacement(pipe.D, guidelines::SoilBehaviour::granular);
  s.vertical.Q_uplift = guidelines::ala2001_uplift_Q_u(ala);
  s.vertical.dz_uplift = guidelines::ala2001_uplift_yield_displacement(
      ala.H, pipe.D, guidelines::SoilBehaviour::granular, 0.01);  // dense sand
  return s;
}

PulloutSetup make_pullout_setup(const InterfaceDefinition& model, const PulloutBox& box) {
  PulloutSetup setup;
  setup.section = build_pullout_section(model, box.pipe, box.sigma_c, box.suction);
  setup.protocol = box.protocol;
  setup.du = box.du;
  return setup;
}

}  // namespace aspi::drivers
