// The DEM engine: spheres, clumps, walls, periodic box; one leapfrog step with the contact law.
#pragma once

#include <iosfwd>
#include <memory>
#include <vector>

#include "dem/clumps.hpp"
#include "dem/contact_law.hpp"
#include "dem/domain.hpp"
#include "dem/material.hpp"
#include "dem/neighbour_list.hpp"
#include "dem/particles.hpp"
#include "dem/wall.hpp"
#include "dem/wall_list.hpp"

namespace aspi::dem {

/// Run settings.
struct Settings {
  double dt = 1e-6;            ///< [s] time step
  Vec3 gravity;                ///< [m/s^2] gravitational acceleration
  double local_damping = 0.0;  ///< [-] Cundall's non-viscous damping coefficient (0.2 thesis)
  double skin = 0.0;           ///< [m] Verlet skin (<= 0: skin_ratio of the largest radius)
  double skin_ratio = 0.2;     ///< [-] automatic skin / largest radius (set at each initialise)
  int threads = 1;             ///< OpenMP threads (results bitwise the same for any count)
  bool track_energy = false;   ///< accumulate dissipation and boundary work
};                             // struct Settings

/// Energy ledger [J]. Conservation: kinetic + potential + elastic + dissipated - boundary_work
/// is constant (up to the time-discretisation error).
struct Energy {
  double kinetic = 0.0;             ///< [J] translational + rotational (half-step velocities)
  double potential = 0.0;           ///< [J] gravitational, -m g.x
  double elastic = 0.0;             ///< [J] stored in normal, tangential and rolling springs
  double dissipated_contact = 0.0;  ///< [J] viscous, sliding, rolling plasticity, clipping
  double dissipated_damping = 0.0;  ///< [J] local non-viscous damping
  double boundary_work = 0.0;       ///< [J] work done on the particles by walls and driven bodies
  double total() const {
    return kinetic + potential + elastic + dissipated_contact + dissipated_damping - boundary_work;
  }
};  // struct Energy

/// Largest time_step_factor of the virtual tests (dt = factor * Simulation::critical_time_step,
/// 0.5 sqrt(m/k_n) at 2.5). The leapfrog scheme is stable for one contact up to 2 sqrt(m/k_n)
/// (two spheres: 1.4) and for a sphere among z neighbours up to about 2 sqrt(m/(z k_n)), 0.8 at
/// the z of 6 of a dense packing; rotations with tangential and rolling springs lower it further.
/// Above the default 1 a case must show, by a run at factor 1, that its results do not move.
inline constexpr double kMaxTimeStepFactor = 2.5;

/// The engine. Set up materials, spheres, clumps, walls; call initialise(); then step().
class Simulation {
 public:
  Simulation(ContactLawSpec law, std::vector<Material> materials, Domain domain, Settings settings);

  Particles particles;
  Clumps clumps;
  std::vector<Wall> walls;
  Domain domain;
  Settings settings;
  std::vector<Material> materials;

  /// Validates the setup, tabulates the material mixing, builds the pair list.
  void initialise();
  /// One step of size settings.dt: forces at x(t), leapfrog to v(t+dt/2) and x(t+dt).
  void step();
  void run(long n_steps) {
    for (long s = 0; s < n_steps; ++s) step();
  }

  double time() const { return time_; }  ///< [s]
  long steps() const { return steps_; }
  const ContactLaw& law() const { return *law_; }
  const PairList& pairs() const { return pairs_; }
  /// Candidate spheres of each wall (rebuilt with the pair list and when a wall has moved).
  const WallList& wall_candidates() const { return wall_list_; }

  /// Number of touching contacts (sphere-sphere and sphere-wall) in the last step.
  long contacts() const { return contacts_; }
  /// Mean coordination number of free spheres (contacts with spheres and walls).
  double coordination() const;
  /// Ratio of the mean unbalanced force to the mean contact force (free spheres).
  double unbalanced_force_ratio() const;
  /// Energy ledger at the start of the last step (time t, synchronised leapfrog estimate:
  /// x(t) = x - dt v, v(t) = mean of the half-step velocities when track_energy is on).
  Energy energy() const;
  /// [Pa] capillary stress tensor (1/V) sum f_cap (x) l over bridges, tension +; V [m^3].
  Eigen::Matrix3d capillary_stress(double volume) const;
  /// Safe step estimate 0.2 * min sqrt(m / k_n) [s] (m of a clump member: its body's); the virtual
  /// tests take time_step_factor (at most kMaxTimeStepFactor) times it.
  double critical_time_step() const;
  /// [m^3] liquid held by the live capillary bridges of the last step (sphere-wall bridges
  /// count half the mirror pair's); degree of saturation = liquid_volume / void volume.
  double liquid_volume() const;
  /// Number of live capillary bridges in the last step.
  long bridges() const { return bridges_; }

  /// Re-computes masses of free spheres after a radius change (sample generation).
  void refresh_masses();

  /// Bitwise checkpoint of the full state (particles, clumps, walls, pairs and history).
  void save(std::ostream& out) const;
  /// Restores a checkpoint written by save() into a simulation built with the same law and
  /// materials. Throws std::runtime_error on a mismatch.
  void load(std::istream& in);

 private:
  void compute_forces();
  template <class Kernel>
  void contact_forces();
  void integrate();
  /// Rebuilds the per-wall candidate spheres and resets the contacts of the others.
  void rebuild_wall_list();
  double range_of(int a, int b) const;

  std::shared_ptr<const ContactLaw> law_;  // immutable, shared by copies
  std::vector<PairConstants> mix_;         // [material_a * n + material_b]
  std::vector<PairConstants> mix_wall_;    // [material * n + wall material]
  PairList pairs_;
  WallList wall_list_;  // candidate spheres per wall
  /// One slice of the force loop: the spheres [lo, hi) and the pairs [k0, k1) whose first
  /// sphere is among them; [c0, c1) its cross pairs (second sphere beyond hi, in a later
  /// slice) in the cross arrays, `incoming` the cross pairs of earlier slices onto its spheres.
  struct Slice {
    int lo = 0, hi = 0;
    std::size_t k0 = 0, k1 = 0;
    std::size_t c0 = 0, c1 = 0;
    std::vector<int> incoming;  // indices into the cross arrays, increasing pair index
    std::vector<int> active;    // own pairs within reach this step
    std::vector<int> dead;      // own pairs out of reach this step
    long touching = 0;          // touching pairs of [k0, k1) this step
    long bridges = 0;           // live bridges of [k0, k1) this step
    long touching_walls = 0;    // sphere-wall contacts of [lo, hi) this step
  };                            // struct Slice
  /// Splits spheres and pairs into `n` slices of about equal pair counts.
  void partition(int n);

  std::vector<Vec3> pair_f_;               // [N] force on i per pair (read where touching)
  std::vector<Slice> slices_;              // cleared whenever the pair list changes
  std::vector<int> cross_k_;               // pairs whose spheres lie in two slices, increasing
  std::vector<unsigned char> cross_live_;  // the cross pair exerted a force this step
  std::vector<Vec3> cross_ti_;             // [N m] torque on i of each cross pair
  std::vector<Vec3> cross_tj_;             // [N m] torque on j of each cross pair
  std::vector<double> pair_cap_;           // [N] capillary attraction per pair (0 when none)
  std::vector<double> pair_diss_;          // [J] contact dissipation of the step per pair
  std::vector<unsigned char> pair_touch_;  // 1 when touching
  std::vector<double> wall_history_;       // [particle][wall] slices of the law's stride
  std::vector<unsigned char> wall_live_;   // per wall candidate: it exerted a force
  std::vector<Vec3> wall_f_;               // [N] per particle per wall force on the particle
  std::vector<double> wall_diss_;          // [J] per particle per wall dissipation
  std::vector<int> wall_touch_;            // per particle number of wall contacts
  std::vector<int> n_contacts_;            // per particle contacts of the step
  std::vector<Vec3> v_prev_;               // [m/s] v(t - dt/2) of the last step (energy only)
  std::vector<Vec3> w_prev_;               // [rad/s] w(t - dt/2) of the last step (energy only)
  double time_ = 0.0;
  long steps_ = 0;
  long contacts_ = 0;
  long bridges_ = 0;
  double max_range_ = 0.0;
  double skin_ = 0.0;  // [m] Verlet skin in use
  Energy ledger_;      // accumulated dissipation and work
  bool initialised_ = false;
};  // class Simulation

}  // namespace aspi::dem
