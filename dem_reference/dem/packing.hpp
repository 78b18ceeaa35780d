// Sample generation: random lattice placement and radius expansion to a target porosity.
#pragma once

#include <cstdint>
#include <vector>

#include "dem/simulation.hpp"

namespace aspi::dem {

/// Particle size distribution given as a gradation: diameters [m], increasing, with the
/// fraction passing by mass (sieve curve) at each, rising from 0 to 1; linear between points.
/// Sampling is by number (the number density is the mass density / d^3).
struct SizeDistribution {
  std::vector<double> diameters;  ///< [m]
  std::vector<double> passing;    ///< [-] mass fraction finer than each diameter
  bool empty() const { return diameters.empty(); }
  /// Throws std::invalid_argument for fewer than two points, d <= 0, non-increasing d or passing
  /// fractions, or passing fractions not from 0 to 1.
  void validate() const;
  /// [m] diameter at the number-cumulative fraction u in [0, 1].
  double diameter_at(double u) const;
  /// [m^3] mean of d^3 over the number distribution.
  double mean_d3() const;
  double d_max() const { return diameters.back(); }  ///< [m]
};                                                   // struct SizeDistribution

/// A particle-refinement zone (docs/theory.md section 8): the specimen's slice of heights [z_lo,
/// z_hi) [m] above its bottom, particles scaled by f_s relative to the base distribution; with
/// scale_surface_tension the zone's liquid has gamma_t times f_s (the capillary scaling law).
struct RefinementZone {
  double z_lo = 0.0;  ///< [m]
  double z_hi = 0.0;  ///< [m]
  double f_s = 1.0;   ///< [-] size scaling factor
  bool scale_surface_tension = true;
};  // struct RefinementZone

/// Places n spheres with diameters f_s * dist.diameter_at(U) at the nodes of a jittered cubic
/// lattice filling [lo, hi] [m] (deterministic for a seed), tagged with `zone`; returns the
/// first index.
int place_graded(Simulation& sim, int n, const SizeDistribution& dist, double f_s, const Vec3& lo,
                 const Vec3& hi, int material, std::uint64_t seed, int zone);

/// Options of the radius expansion.
struct ExpansionOptions {
  double target_porosity = 0.40;     ///< [-] stop growing at this porosity of the sample volume
  double growth_per_step = 2e-4;     ///< [-] relative radius growth per step
  double generation_friction = 0.0;  ///< [rad] friction during growth (lower: denser)
  double unbalanced_limit = 0.01;    ///< [-] relaxation ends below this unbalanced force ratio
  long max_steps = 200000;           ///< give up (returns false) beyond this many steps
};                                   // struct ExpansionOptions

/// Places n spheres of radii uniform in [r_min, r_max] [m] at the nodes of a jittered cubic
/// lattice filling the box [lo, hi] [m], deterministic for a seed; returns the first index.
int place_on_lattice(Simulation& sim, int n, double r_min, double r_max, const Vec3& lo,
                     const Vec3& hi, int material, std::uint64_t seed);

/// Grows all free spheres' radii (keeping their distribution) until the porosity of
/// `volume` [m^3] reaches the target, then relaxes. Friction is set to generation_friction
/// meanwhile and restored. Calls sim.initialise(). Returns true when the target was reached.
bool expand_radii(Simulation& sim, double volume, const ExpansionOptions& opt);

/// [-] porosity of free spheres in `volume` [m^3] (overlaps neglected).
double porosity(const Simulation& sim, double volume);

}  // namespace aspi::dem
