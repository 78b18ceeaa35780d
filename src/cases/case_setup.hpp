// Turns a case definition into the setup of its element test (pull-out or direct shear).
#pragma once

#include "cases/case_file.hpp"
#include "drivers/direct_shear.hpp"
#include "drivers/pullout.hpp"

namespace aspi::cases {

/// The pull-out setup of a pull-out case: the section from build_pullout_section at the case's
/// nominal pressure and suction, its protocol and step. Throws std::invalid_argument if the
/// case is not a pull-out.
drivers::PulloutSetup make_pullout_setup(const CaseDefinition& c);

/// The direct-shear setup of a direct-shear case (normal condition, suction, protocol, step).
/// Throws std::invalid_argument if the case is not a direct shear.
drivers::DirectShearSetup make_direct_shear_setup(const CaseDefinition& c);

}  // namespace aspi::cases
