// Interface direct-shear virtual test: a specimen sheared over a clump-row surface (docs/theory.md
// section 8).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "dem/packing.hpp"
#include "dem/simulation.hpp"

namespace aspi::dem {

/// Setup of one interface direct-shear test. The surface is one rigid clump of spheres of
/// diameter D on a rectangular grid: spacing dl along the shear direction x, set by the axial
/// roughness R_n = (D - sqrt(D^2 - dl^2)) / 2 / d50, and spacing across (y) either dl (square
/// grid, the default) or a given across_spacing (the thesis' pipe: 1.2 degree circumferential
/// spacing, about 1.07 mm on its 102 mm diameter, i.e. ridges across the shear direction);
/// x (shear) and y are periodic (or walled: rigid_walls): dl is rounded so that a whole number
/// fits the length; across, the width becomes a whole number of dl (square grid) or is kept with
/// across_spacing rounded to fit it.
struct DirectShearSpec {
  double length = 12e-3;            ///< [m] box length along the shear direction x (periodic)
  double width = 12e-3;             ///< [m] box width along y (periodic)
  double height = 10e-3;            ///< [m] specimen height above the surface spheres' tops
  double d_min = 1e-3;              ///< [m] smallest particle diameter (uniform distribution)
  double d_max = 2e-3;              ///< [m] largest particle diameter
  double porosity = 0.40;           ///< [-] target of the radius expansion (nominal, see README)
  Material soil;                    ///< specimen particles
  Material surface;                 ///< interface clump spheres
  double sphere_diameter = 4.5e-3;  ///< [m] D of the surface spheres
  double roughness = 0.1;           ///< [-] R_n
  double across_spacing = 0.0;      ///< [m] sphere spacing along y (0: the same as along x)
  /// Side boundaries: false, x and y periodic; true, the thesis' calibration box (Chapter 7):
  /// four frictionless rigid side walls (with the frictionless bottom plane, five) around the
  /// specimen and the interface clump passing beneath them, long enough for the whole shear.
  bool rigid_walls = false;
  double sigma_n = 50e3;                  ///< [Pa] normal stress (CNL target, CNS initial)
  bool cns = false;                       ///< constant normal stiffness instead of constant load
  double k_cns = 0.0;                     ///< [Pa/m] CNS stiffness d sigma / d dilation
  double velocity = 0.05;                 ///< [m/s] surface speed
  double displacement = 3e-3;             ///< [m] monotonic: total shear displacement
  int cycles = 0;                         ///< two-way cycles (0: monotonic)
  double amplitude = 1e-3;                ///< [m] cyclic displacement amplitude
  double damping = 0.2;                   ///< [-] local non-viscous damping
  double gravity = 9.81;                  ///< [m/s^2] along -z
  double time_step_factor = 1.0;          ///< [-] dt = factor * critical_time_step()
  std::uint64_t seed = 1;                 ///< lattice jitter and radii
  double consolidation_tolerance = 0.02;  ///< [-] |sigma - sigma_n| / sigma_n to start shear
  long max_consolidation_steps = 200000;  ///< numerical failure beyond this
  std::string capillary = "none";  ///< capillary slot: none | willett | rabinovich | laplace_young
  double suction = 0.0;            ///< [Pa] laplace_young: imposed matric suction s = u_a - u_w
  double bridge_volume = 0.0;      ///< [m^3] willett, rabinovich: liquid per bridge
  double contact_angle = 0.0;      ///< [rad] liquid-solid contact angle theta
  /// Particle size distribution (diameters [m], passing fractions [-] by number, increasing);
  /// empty: uniform in [d_min, d_max]. Refinement zones by height above the surface.
  SizeDistribution gradation;
  std::vector<RefinementZone> zones;
};  // struct DirectShearSpec

/// One history row.
struct ShearRecord {
  long step = 0;
  double time = 0.0;          ///< [s]
  double displacement = 0.0;  ///< [m] surface displacement since shear start
  double tau = 0.0;           ///< [Pa] shear stress on the surface (resisting its motion +)
  double sigma_n = 0.0;       ///< [Pa] normal stress on the top wall, compression +
  double dilation = 0.0;      ///< [m] top wall rise since shear start
  double coordination = 0.0;  ///< [-] mean contacts per free particle
  double unbalanced = 0.0;    ///< [-] unbalanced force ratio
  double capillary_zz = 0.0;  ///< [Pa] vertical capillary stress, tension +
  double saturation = 0.0;    ///< [-] degree of saturation: bridge liquid / void volume
};                            // struct ShearRecord

/// Builds the specimen, consolidates it and shears it; the state checkpoints with save().
class DirectShear {
 public:
  enum class Phase : int { setup = 0, shear = 1, done = 2 };

  explicit DirectShear(const DirectShearSpec& spec);

  /// Places the surface and the particles, expands them to the porosity target and
  /// consolidates to sigma_n. Throws std::runtime_error when consolidation does not converge.
  void prepare();
  /// Up to n shear steps; stops early when the loading programme ends. Returns the phase.
  Phase advance(long n);
  ShearRecord record() const;

  Simulation& sim() { return *sim_; }
  const Simulation& sim() const { return *sim_; }
  Phase phase() const { return phase_; }
  /// [-] roughness realised by the rounded spacing, and the spacing dl [m].
  double roughness() const { return roughness_; }
  double spacing() const { return spacing_; }
  double spacing_across() const { return spacing_y_; }  ///< [m] spacing along y
  double area() const { return area_; }                 ///< [m^2] nominal shear area
  /// [m^3] volume between the walls not taken by the surface spheres.
  double free_volume() const;
  int cycles_done() const { return cycles_done_; }

  void save(std::ostream& out) const;
  void load(std::istream& in);

 private:
  void start_shear();
  DirectShearSpec spec_;
  std::unique_ptr<Simulation> sim_;
  Phase phase_ = Phase::setup;
  double spacing_ = 0.0;         // [m] along x (shear direction)
  double spacing_y_ = 0.0;       // [m] along y (across)
  double roughness_ = 0.0;       // [-]
  double area_ = 0.0;            // [m^2]
  double clump_fraction_ = 1.0;  // [-] share of the clump's length under the specimen
  double displacement_ = 0.0;    // [m]
  double direction_ = 1.0;       // [-] +1 or -1
  int cycles_done_ = 0;
  bool reached_negative_ = false;  // cyclic: went to -amplitude in the current cycle
};                                 // class DirectShear

}  // namespace aspi::dem
