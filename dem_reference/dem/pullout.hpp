// Pipe pull-out virtual test: the half model of the thesis' Chapter 7 (Table 7.1 zones, clump
// pipe).
#pragma once

#include <array>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "dem/packing.hpp"
#include "dem/simulation.hpp"

namespace aspi::dem {

/// One refinement zone of the pull-out model (thesis Table 7.1): particle sizes times f_s, and
/// a square shell of (minimum) thickness `thickness` [m] around the previous zone (the first
/// around the pipe); the last zone fills the rest of the domain whatever its thickness.
struct PulloutZone {
  double f_s = 1.0;                   ///< [-] size scaling factor
  double thickness = 0.0;             ///< [m] minimum shell thickness (crown, springline, invert)
  bool scale_surface_tension = true;  ///< gamma_t times f_s (the capillary scaling law)
};                                    // struct PulloutZone

/// The axial layout of the pipe clump's spheres (thesis Chapter 7): spacing dl from the
/// roughness, R_n = (d - sqrt(d^2 - dl^2)) / 2 / d50 with d the sphere diameter and d50 that of
/// zone A, and the periodic thickness as a whole number of spacings.
struct AxialLayout {
  double spacing = 0.0;    ///< [m] dl
  int count = 0;           ///< spacings in the period
  double period = 0.0;     ///< [m] count * dl
  double roughness = 0.0;  ///< [-] R_n realised by dl
};                         // struct AxialLayout

/// [m] dl = sqrt(d^2 - (d - 2 R_n d50)^2); throws std::invalid_argument unless 0 < 2 R_n d50 < d.
double axial_spacing(double sphere_diameter, double roughness, double d50);
/// dl from R_n, then the whole number of spacings nearest to period_target [m] (at least 1).
AxialLayout axial_layout(double sphere_diameter, double roughness, double d50,
                         double period_target);
/// Number of circumferential intervals over the half circumference (crown to invert, pi rad)
/// for a target angular spacing [rad]: rows sit at k pi / n, k = 0..n.
int circumferential_intervals(double spacing);

/// Reporting sectors (thesis Chapter 7): +-5 degrees about the crown (0), shoulder (45),
/// springline (90), haunch (135) and invert (180 degrees from the crown).
constexpr int kSectors = 5;
constexpr std::array<const char*, kSectors> kSectorNames{"crown", "shoulder", "springline",
                                                         "haunch", "invert"};
/// Sector of a pipe sphere row at angle theta [rad] from the crown, or -1 outside all five.
int sector_of(double theta);

/// Square-shell zone layout about the pipe axis at (y = 0, z = zc) in the half domain
/// [0, W] x [0, H]: zone k spans max(|y|, |z - zc|) in [b_{k-1}, b_k) with b_{-1} the pipe
/// (radius R), b_k = R + the thicknesses of zones 0..k; the last zone takes all beyond.
struct ZoneLayout {
  double R = 0.0;             ///< [m] pipe outer radius
  double W = 0.0;             ///< [m] half-model width
  double H = 0.0;             ///< [m] height
  double zc = 0.0;            ///< [m] pipe centre height
  std::vector<double> outer;  ///< [m] b_k of each zone (last: +infinity)
  /// Zone of the point (y, z) [m] outside the pipe.
  int zone_of(double y, double z) const;
  /// [m^2] area of zone k in the half cross-section (the pipe's half disc excluded).
  double area(int k) const;
};  // struct ZoneLayout

/// Setup of one pull-out. Coordinates: x along the pipe axis (periodic, the pull direction),
/// y across (0 on the frictionless centre symmetry wall, W on the frictionless side wall),
/// z up (0 on the bottom wall). The soil's base size distribution is uniform by number in
/// [d_min, d_max] (zone k: times f_s), d50 = (d_min + d_max) / 2.
struct PulloutSpec {
  double pipe_diameter = 0.102;     ///< [m] D (outer envelope of the clump spheres)
  double sphere_diameter = 4.5e-3;  ///< [m] d of the pipe clump's spheres
  double roughness = 1.01;          ///< [-] R_n (normalised by d50 of zone A)
  double circumferential_spacing = 1.2 * M_PI / 180.0;  ///< [rad]
  double width = 0.3;                                   ///< [m] W, half model
  double height = 0.71;                  ///< [m] H, bottom wall to top wall at generation
  double pipe_centre_height = 0.35;      ///< [m] zc above the bottom wall
  double period = 34e-3;                 ///< [m] periodic thickness target along the axis
  double d_min = 0.25e-3;                ///< [m] base distribution (zone factor 1)
  double d_max = 0.5e-3;                 ///< [m]
  double porosity = 0.396;               ///< [-] radius-expansion target (free volume)
  std::vector<PulloutZone> zones;        ///< refinement zones, innermost first (>= 1)
  Material soil;                         ///< soil particles (each zone copies it)
  Material pipe;                         ///< pipe clump spheres
  double nominal_pressure = 34e3;        ///< [Pa] sigma_c', nominal vertical stress at the pipe
  double unit_weight = 17e3;             ///< [N/m^3] gamma' of the soil above the pipe
  double crown_depth = 0.2;              ///< [m] H_c0, the real depth to the crown
  double top_friction = M_PI / 2;        ///< [rad] top and bottom walls (90 deg: no slip)
  double pull_velocity = 2e-3;           ///< [m/s]
  double pull_displacement = 20e-3;      ///< [m]
  double unbalanced_limit = 0.01;        ///< [-] equilibrium criterion
  double wall_speed_limit = 1e-5;        ///< [m/s] equilibrium criterion on the top wall
  long min_equilibrium_steps = 2000;     ///< before the criteria are checked
  long max_equilibrium_steps = 2000000;  ///< numerical failure beyond this
  double damping = 0.2;                  ///< [-] local non-viscous damping
  double gravity = 9.81;                 ///< [m/s^2] along -z
  double time_step_factor = 1.0;         ///< [-] dt = factor * critical_time_step()
  /// [-] the factor from the start of the pull on; 0: time_step_factor. One equilibrated packing
  /// (the same for any value: the equilibrium runs at time_step_factor) pulled with two steps.
  double pull_time_step_factor = 0.0;
  std::uint64_t seed = 1;                ///< lattice jitter and radii
  std::string capillary = "none";  ///< capillary slot: none | willett | rabinovich | laplace_young
  double suction = 0.0;            ///< [Pa] laplace_young: matric suction
  double bridge_volume = 0.0;      ///< [m^3] willett, rabinovich
  double contact_angle = 0.0;      ///< [rad]

  /// [Pa] the top wall's servo target sigma_c' - gamma' H_c0 (thesis Chapter 7).
  double top_stress() const { return nominal_pressure - unit_weight * crown_depth; }
  double d50_zone_a() const { return 0.5 * (d_min + d_max) * zones.front().f_s; }  ///< [m]
};  // struct PulloutSpec

/// One history row (the full pipe per metre: the half model's force times 2 over its length).
struct PulloutRecord {
  long step = 0;
  double time = 0.0;           ///< [s]
  double displacement = 0.0;   ///< [m] pull displacement since the pull started
  double force = 0.0;          ///< [N/m] pull-out resistance T per metre of pipe
  double settlement = 0.0;     ///< [m] pipe's downward movement since the pull started, down +
  double top_stress = 0.0;     ///< [Pa] top wall normal stress, compression +
  double top_position = 0.0;   ///< [m] top wall height
  double mean_pressure = 0.0;  ///< [Pa] soil-pipe normal stress over the half circumference
  std::array<double, kSectors> pressure{};  ///< [Pa] normal contact stress per sector, comp. +
  std::array<double, kSectors> shear{};     ///< [Pa] axial shear stress, resisting the pull +
  double unbalanced = 0.0;                  ///< [-] unbalanced force ratio
  double coordination = 0.0;                ///< [-]
};                                          // struct PulloutRecord

/// Builds the half model, brings it to equilibrium and pulls the pipe; checkpoints with save().
class Pullout {
 public:
  enum class Phase : int { setup = 0, equilibrium = 1, pull = 2, done = 3 };

  /// Checks the spec and builds the pipe and walls (throws std::invalid_argument).
  explicit Pullout(const PulloutSpec& spec);

  /// Places the zones' particles and expands them (frictionless, no gravity, pipe fixed); then
  /// friction and gravity on, the top wall servoed and the pipe's vertical movement released.
  void prepare();
  /// Up to n steps of equilibration or pull; returns the phase. Throws std::runtime_error when
  /// equilibrium is not reached within max_equilibrium_steps.
  Phase advance(long n);
  PulloutRecord record() const;

  Simulation& sim() { return *sim_; }
  const Simulation& sim() const { return *sim_; }
  Phase phase() const { return phase_; }
  const AxialLayout& axial() const { return axial_; }
  const ZoneLayout& zones() const { return layout_; }
  /// Circumferential intervals n: the pipe's rows sit at k pi / n from the crown, k = 0..n.
  int rows() const { return rows_; }
  /// [m^3] volume the soil can take: the box less the pipe's half disc.
  double free_volume() const;
  /// [Pa] sigma_v at the pipe centre's level from the DEM's own weight: top wall stress plus
  /// the free spheres' weight above that level over the plan area (no side friction).
  double geostatic_stress_at_centre() const;
  std::vector<long> zone_counts() const;  ///< particles per zone
  long equilibrium_steps() const { return equilibrium_steps_; }
  /// [m] the pipe's settlement from its release to the start of the pull (down +).
  double settlement_before_pull() const { return pipe_z_release_ - pipe_z_pull_; }

  void save(std::ostream& out) const;
  void load(std::istream& in);

 private:
  void place_zones();
  void release();
  void move_pipe();
  PulloutSpec spec_;
  std::unique_ptr<Simulation> sim_;
  AxialLayout axial_;
  ZoneLayout layout_;
  int rows_ = 0;               // circumferential intervals n (rows at k pi / n, k = 0..n)
  std::vector<double> theta_;  // [rad] per pipe member (members order)
  Phase phase_ = Phase::setup;
  double displacement_ = 0.0;    // [m]
  double pipe_z_release_ = 0.0;  // [m] clump centroid height at release
  double pipe_z_pull_ = 0.0;     // [m] clump centroid height when the pull starts
  long equilibrium_steps_ = 0;
};  // class Pullout

}  // namespace aspi::dem
