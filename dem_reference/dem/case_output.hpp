// Output files of aspi-dem runs that are the DEM's own: the particle snapshots (aspi::io VTU).
#pragma once

#include <string>

#include "dem/simulation.hpp"

namespace aspi::dem {

/// "snapshots/particles_<step, 9 digits>.vtu": the snapshot of `step`, relative to the run's
/// directory (zero-padded, so the names sort by step).
std::string snapshot_name(long step);

/// The spheres as a VTU point set: radius [m], velocity [m/s] (the active vectors) and the
/// index of the clump a sphere belongs to (-1 for a free sphere).
std::string particles_vtu(const Simulation& sim);

}  // namespace aspi::dem
