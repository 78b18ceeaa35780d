// The virtual laboratory tests of aspi-dem as the run frame drives them, one per case kind.
#pragma once

#include <memory>

#include "dem/case_file.hpp"
#include "dem/run_frame.hpp"

namespace aspi::dem {

/// `kind: direct_shear`: consolidation, then monotonic or cyclic shear (direct_shear_run.cpp).
std::unique_ptr<VirtualTest> make_direct_shear_run(const CaseSpec& c);
/// `kind: triaxial`: isotropic consolidation, then compression; no checkpoint
/// (triaxial_run.cpp).
std::unique_ptr<VirtualTest> make_triaxial_run(const CaseSpec& c);
/// `kind: pullout`: equilibrium under the top wall's servo, then the pull, with a progress line
/// on stderr (pullout_run.cpp).
std::unique_ptr<VirtualTest> make_pullout_run(const CaseSpec& c);

}  // namespace aspi::dem
