// Turns a case definition into the setup of its element test (pull-out or direct shear).
#pragma once

#include "cases/case_file.hpp"
#include "drivers/direct_shear.hpp"
#include "drivers/pullout.hpp"
#include "drivers/pullout_section_builder.hpp"

namespace aspi::cases {

/// The box of a pull-out case (its pipe, nominal pressure, suction, protocol and step), for a run
/// with any interface. Throws std::invalid_argument if the case is not a pull-out.
drivers::PulloutBox pullout_box(const CaseDefinition& c);

/// The pull-out setup of a pull-out case: drivers::make_pullout_setup of its own interface in
/// its box. Throws std::invalid_argument if the case is not a pull-out.
drivers::PulloutSetup make_pullout_setup(const CaseDefinition& c);

/// The direct-shear setup of a direct-shear case (normal condition, suction, protocol, step).
/// Throws std::invalid_argument if the case is not a direct shear.
drivers::DirectShearSetup make_direct_shear_setup(const CaseDefinition& c);

}  // namespace aspi::cases
