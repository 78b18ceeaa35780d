// Output files of aspi-dem runs: atomic writes, VTU particle snapshots, the ParaView collection.
#pragma once

#include <filesystem>
#include <string>

#include "dem/simulation.hpp"

namespace aspi::dem {

/// Writes text to path through a temporary name, so an interrupted run leaves no half file.
void write_atomic(const std::filesystem::path& path, const std::string& text);

/// The spheres as a VTU point set (radius, velocity, clump index).
std::string vtu(const Simulation& sim);

/// Writes the snapshot at the current step to dir/snapshots/particles_<step>.vtu.
void write_snapshot(const std::filesystem::path& dir, const Simulation& sim);

/// Writes dir/particles.pvd listing every dir/snapshots/*.vtu in step order.
void write_pvd(const std::filesystem::path& dir);

}  // namespace aspi::dem
