// Walled triaxial (or oedometric) compression of a cubic DEM sample: the capillary scaling-law
// check of docs/theory.md section 8 (peak deviatoric stress, dry or at suction).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "dem/packing.hpp"
#include "dem/simulation.hpp"

namespace aspi::dem {

/// Setup of one compression test: a cube of side L between six frictionless walls, radius
/// expansion to a porosity, isotropic consolidation to sigma_3 (all walls servo), then the top
/// wall moves down at a constant strain rate while the four lateral walls servo to sigma_3
/// (triaxial) or stay fixed (oedometric). No gravity.
struct TriaxialSpec {
  double side = 2e-3;              ///< [m] initial cube side L
  double d_min = 0.1e-3;           ///< [m] smallest diameter (uniform by number) before f_s
  double d_max = 0.2e-3;           ///< [m] largest diameter before f_s
  SizeDistribution gradation;      ///< replaces [d_min, d_max] when not empty
  double f_s = 1.0;                ///< [-] size scaling factor applied to every diameter
  double porosity = 0.40;          ///< [-] radius-expansion target
  Material soil;                   ///< particles (its surface_tension is used as given)
  double sigma_3 = 34e3;           ///< [Pa] confining stress
  bool oedometric = false;         ///< lateral walls fixed after consolidation
  double strain_rate = 1.0;        ///< [1/s] axial strain rate of the top wall
  double axial_strain = 0.05;      ///< [-] end of the test
  std::string capillary = "none";  ///< none | willett | rabinovich | laplace_young
  double suction = 0.0;            ///< [Pa] laplace_young
  double bridge_volume = 0.0;      ///< [m^3] closed forms
  double contact_angle = 0.0;      ///< [rad]
  double damping = 0.2;            ///< [-] local non-viscous damping
  double time_step_factor = 1.0;   ///< [-] dt = factor * critical_time_step()
  std::uint64_t seed = 1;
  double consolidation_tolerance = 0.02;  ///< [-] relative stress error to start compression
  long max_consolidation_steps = 300000;  ///< numerical failure beyond this
};                                        // struct TriaxialSpec

/// One history row (stresses compression +).
struct TriaxialRecord {
  long step = 0;
  double time = 0.0;               ///< [s]
  double axial_strain = 0.0;       ///< [-] (H0 - H) / H0
  double volumetric_strain = 0.0;  ///< [-] 1 - V / V0, compression +
  double sigma_1 = 0.0;            ///< [Pa] axial stress (top wall)
  double sigma_3 = 0.0;            ///< [Pa] mean lateral wall stress
  double q = 0.0;                  ///< [Pa] deviatoric stress sigma_1 - sigma_3
  double coordination = 0.0;       ///< [-]
  double capillary_mean = 0.0;     ///< [Pa] mean capillary stress, tension +
  double saturation = 0.0;         ///< [-] bridge liquid / void volume
};                                 // struct TriaxialRecord

/// Builds, consolidates and compresses the sample.
class Triaxial {
 public:
  enum class Phase : int { setup = 0, compression = 1, done = 2 };
  explicit Triaxial(const TriaxialSpec& spec);
  /// Placement, expansion, isotropic consolidation. Throws std::runtime_error when it fails.
  void prepare();
  /// Up to n compression steps; returns the phase.
  Phase advance(long n);
  TriaxialRecord record() const;
  Simulation& sim() { return *sim_; }
  const Simulation& sim() const { return *sim_; }
  Phase phase() const { return phase_; }
  double box_volume() const;  ///< [m^3] between the walls

 private:
  void update_areas();
  TriaxialSpec spec_;
  std::unique_ptr<Simulation> sim_;
  Phase phase_ = Phase::setup;
  double h0_ = 0.0;  // [m] height at the start of compression
  double v0_ = 0.0;  // [m^3] volume at the start of compression
};                   // class Triaxial

}  // namespace aspi::dem
