// Element-test setups from case definitions (SI throughout).
#include "cases/case_setup.hpp"

#include <stdexcept>

namespace aspi::cases {

drivers::PulloutBox pullout_box(const CaseDefinition& c) {
  if (c.kind != CaseKind::pullout)
    throw std::invalid_argument("case '" + c.name + "' is not a pull-out case");
  drivers::PulloutBox box;
  box.pipe = c.pipe;
  box.sigma_c = c.nominal_pressure;
  box.suction = c.suction;
  box.protocol = c.protocol;
  box.du = c.step;
  return box;
}

drivers::PulloutSetup make_pullout_setup(const CaseDefinition& c) {
  return drivers::make_pullout_setup(c.interface, pullout_box(c));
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
