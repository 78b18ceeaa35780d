// Element-test setups from case definitions (SI throughout).
#include "cases/case_setup.hpp"

#include <stdexcept>

namespace aspi::cases {

drivers::PulloutSetup make_pullout_setup(const CaseDefinition& c) {
  if (c.kind != CaseKind::pullout)
    throw std::invalid_argument("case '" + c.name + "' is not a pull-out case");
  drivers::PulloutSetup setup;
  setup.section =
      drivers::build_pullout_section(c.interface, c.pipe, c.nominal_pressure, c.suction);
  setup.protocol = c.protocol;
  setup.du = c.step;
  return setup;
}

drivers::DirectShearSetup make_direct_shear_setup(const CaseDefinition& c) {
  if (c.kind != CaseKind::direct_shear)
    throw std::invalid_argument("case '" + c.name + "' is not a direct-shear case");
  drivers::DirectShearSetup setup;
  setup.sigma_n0 = c.normal_stress;
  setup.normal = c.normal;
  setup.external.suction = c.suction;
  setup.protocol = c.protocol;
  setup.du = c.step;
  return setup;
}

}  // namespace aspi::cases
