// Builds the pipe-section setup of a pull-out test from the pipe, the box and the soil model.
#pragma once

#include "drivers/interface_definition.hpp"
#include "drivers/pullout.hpp"
#include "drivers/shear_protocol.hpp"
#include "interface/pipe_section.hpp"

namespace aspi::drivers {

struct PipeGeometry {
  double D = 0.102;              ///< outside diameter (m)
  double wall = 0.004;           ///< wall thickness (m)
  double density = 7930.0;       ///< steel density (kg/m^3)
  double contents_weight = 0.0;  ///< weight of contents per length (N/m)
  double weight() const;         ///< self-weight plus contents per length (N/m)
};

/// The section of the thesis's test box (docs/theory.md section 10): nominal net pressure sigma_c
/// at the pipe centre, K0 from the soil (lowered by suction through K0_unsaturated_drop), CNS
/// stiffness 4G/D with G from Oztoprak-Bolton at the mean initial (Bishop) contact stress, bearing
/// and uplift springs of ALA 2001 for the equivalent cover H = sigma_c / gamma.
interface::PipeSectionSetup build_pullout_section(const InterfaceDefinition& model,
                                                  const PipeGeometry& pipe, double sigma_c,
                                                  double suction);

/// A pull-out test in the box without its interface (a case's pipe, box, protocol and step).
struct PulloutBox {
  PipeGeometry pipe;       ///< diameter, wall, density, contents (SI)
  double sigma_c = 0.0;    ///< nominal net vertical pressure at the pipe centre (Pa), compression +
  double suction = 0.0;    ///< matric suction around the pipe (Pa), >= 0
  ShearProtocol protocol;  ///< displacement protocol (m)
  double du = 5e-6;        ///< nominal displacement increment (m)
};

/// The setup of the box's pull-out with `model`: the section from build_pullout_section at the
/// box's pressure and suction, its protocol and step.
PulloutSetup make_pullout_setup(const InterfaceDefinition& model, const PulloutBox& box);

}  // namespace aspi::drivers
