// The hybrid interface element of one pipe cross-section: interface points around the
// circumference, each confined by the cavity stiffness 4G/D, and the pipe's vertical equilibrium.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "interface/material_point_state.hpp"

namespace aspi::interface {

/// Hyperbolic vertical soil spring F(w) = w / (A + B |w|) (Trautmann/ALA form, A = 0.15 dz/Q,
/// B = 0.85/Q), with bearing capacity below the pipe and uplift capacity above.
struct VerticalSpring {
  double Q_bearing = 0.0;   ///< bearing capacity Q_d (N/m), w > 0 (settlement)
  double dz_bearing = 0.0;  ///< mobilisation displacement of bearing (m)
  double Q_uplift = 0.0;    ///< uplift capacity Q_u (N/m), w < 0 (lift)
  double dz_uplift = 0.0;   ///< mobilisation displacement of uplift (m)
  /// Settlement w (m, down +) that mobilises the upward force F (N/m); throws if F exceeds
  /// the capacity on that side (the pipe would plunge or pull out of the ground).
  double displacement_for(double F) const;
};

struct PipeSectionSetup {
  double D = 0.102;       ///< outside diameter (m)
  double weight = 0.0;    ///< submerged weight of pipe and contents per length (N/m), down +
  double sigma_c = 34e3;  ///< nominal vertical net pressure at the pipe centre (Pa)
  double K0 = 0.5;        ///< at-rest earth pressure coefficient (-)
  double k_cns = 3e7;     ///< normal stiffness of the surroundings 4G/D (Pa/m), on expansion
  /// Unloading/reloading stiffness of the surroundings relative to k_cns (>= 1): cavity expansion
  /// loads the soil plastically with the large-strain modulus; it unloads elastically, stiffer.
  double unloading_ratio = 1.0;
  /// Substeps of a trial (m of slip). A trial (a structural solver's Newton iterate may slip a
  /// node by millimetres) is integrated on a grid from the committed slip. The first substep is
  /// min_substep after a reversal, else the length the grid had reached at the committed state.
  /// Each next one follows the local error estimate of backward Euler, half the change of the
  /// points' stress increments over the last two substeps, against substep_tolerance * sigma_c:
  /// it grows (at most doubling) where the response is steady and shrinks (at most halving)
  /// where it turns, within [min_substep, max_substep]. min_substep == max_substep is a uniform
  /// grid. A trial that fails is split into equal substeps instead, up to kMaxSubsteps.
  double min_substep = 1e-4;
  double max_substep = 1e-4;
  double substep_tolerance = 1e-3;  ///< local error per substep relative to sigma_c (-)
  /// Slip increments from the committed state up to this (m) are answered by the committed
  /// consistent tangent, without integrating (a pipeline's anchored stretches, whose nodes move
  /// by round-off); the force error is of order k_t du^2 over the model's shortest length
  /// (~0.05 mm). 0 (the element tests) integrates every trial.
  double linear_slip = 0.0;
  VerticalSpring vertical;  ///< vertical soil spring for the pipe's rigid settlement
  ExternalState external;   ///< suction around the pipe
};

/// Points around the circumference: crown (0), shoulder (45), springline (90), haunch (135) and
/// invert (180 degrees from the crown); by left-right symmetry the middle three count twice.
class PipeSection {
 public:
  static constexpr int kPoints = 5;
  static constexpr int kMaxSubsteps = 1024;
  static constexpr int kMaxGrid = 1 << 16;  ///< most grid substeps of one trial
  static constexpr int kKeptStates = 16;    ///< most strided grid states kept (see grid_substeps)
  static const std::array<const char*, kPoints>& point_names();

  PipeSection(const InterfaceModel& model, const PipeSectionSetup& setup);

  /// Solves the normal openings of all points for axial slip u (m) and the resulting
  /// settlement, in substeps from the committed slip (see max_substep). Returns false (state
  /// unchanged) if a point or the Newton solve fails even in the finest substeps.
  bool trial(double u, std::string& why);
  void update();
  void revert();
  /// Appends the committed state (points, largest openings, settlement) to `out`; restore()
  /// reads it back and advances `in` (checkpoints of a structural analysis).
  void save(std::vector<double>& out) const;
  void restore(const double*& in);

  double resistance() const;  ///< axial force per length T = pi D <tau> (N/m)
  /// Consistent tangent dT/du of the last successful trial (N/m per m of slip): the points'
  /// tangents with the openings' response dv/du = -J^-1 df/du of the section's equilibrium.
  double resistance_tangent() const { return dT_du_; }
  double mean_shear_stress() const;         ///< <tau> over the circumference (Pa)
  double mean_contact_pressure() const;     ///< <sigma_n> (Pa)
  double settlement() const { return w_; }  ///< pipe settlement (m), down +
  double contact_pressure(int i) const { return points_[i].trial_state().forces[1]; }
  double opening(int i) const { return points_[i].trial_state().gradients[1]; }
  const MaterialPointState& point(int i) const { return points_[i]; }
  /// Substeps integrated (section equilibria solved) since construction: a cost measure for
  /// benchmarks and tests, not part of the state.
  long integrated_substeps() const { return integrated_substeps_; }
  /// Grid states kept for the next trials since the last commit (at most kKeptStates + 1).
  int kept_grid_states() const { return kept_used_ + (tip_index_ > 0 ? 1 : 0); }
  /// Initial contact pressure of point i before shearing (Pa).
  double initial_pressure(int i) const { return sigma0_[i] + phi_[i] * setup_.weight; }

 private:
  double weighted_mean(const std::array<double, kPoints>& values) const;
  /// Pressure change of the surroundings at point i for opening v, and its slope (Pa, Pa/m),
  /// given the largest opening reached so far v_max (m).
  double surroundings(double v, double v_max, double& slope) const;
  /// Integrates from the committed state to slip u in substeps on the grid from the committed
  /// slip (see min_substep), then one last substep to u. The grid depends only on the path. A
  /// structural solver's next Newton iterate in the same direction starts from the furthest kept
  /// grid state short of it, with the same result as integrating the whole way again: the kept
  /// states are the furthest one reached (the tip) and every stride-th one, at most kKeptStates;
  /// when they would be more, every other one is dropped and the stride doubles. So a section
  /// holds a bounded number of states (kilobytes) whatever the length of its trials.
  bool grid_substeps(double u, std::string& why);
  /// What the substep from a grid state needs of it and of the grid state before it.
  struct GridPoint {
    double slip = 0.0;                                    // distance from the committed slip (m)
    double next = 0.0;                                    // length of the substep that follows (m)
    std::array<double, kPoints> opening{};                // points' normal openings (m)
    std::array<std::array<double, 2>, kPoints> forces{};  // points' [tau, sigma_n] (Pa)
  };
  GridPoint committed_grid_point() const;
  /// The grid point of the points' base states at `slip`, with the next substep `next` (m).
  GridPoint base_grid_point(double slip, double next) const;
  /// Local error estimate of the substep of length h from grid point `at` just integrated (the
  /// points' trial states), relative to sigma_c: 0.5 |dx_h - (h / h_at) dx_at| for the points'
  /// shear stress and contact pressure, dx_at the increment from `before` to `at`.
  double substep_error(const GridPoint& before, const GridPoint& at, double h) const;
  /// Record slot r (0..kKeptStates for the strided states, kKeptStates + 1 for the tip) takes
  /// the points' base states at grid index k; load_state makes slot r the points' base again.
  void keep_state(int slot, int k, const GridPoint& before, const GridPoint& at);
  void load_state(int slot);
  void forget_grid();  ///< drops the kept grid states (a commit, a reversal, a restore)
  /// Integrates from the committed state to slip u in n equal substeps (the fallback when a grid
  /// substep fails).
  bool substeps(double u, int n, std::string& why);
  /// Section equilibrium at slip u from the points' base states (one substep), the openings
  /// starting from `guess` (m) where given, else from the base.
  bool equilibrate(double u, const Eigen::Matrix<double, kPoints, 1>* guess, std::string& why);

  PipeSectionSetup setup_;
  std::vector<MaterialPointState> points_;
  std::array<double, kPoints> cos_theta_{};    // cosine of the angle from the crown (-)
  std::array<double, kPoints> omega_{};        // circumferential weight (share of pi D)
  std::array<double, kPoints> sigma0_{};       // geostatic contact pressure (Pa)
  std::array<double, kPoints> phi_{};          // pressure per unit upward soil force (1/m)
  std::array<double, kPoints> v_max_{};        // largest opening reached (committed), per point (m)
  std::array<double, kPoints> v_max_trial_{};  // the same through the substeps of the trial (m)
  double w_ = 0.0, w_committed_ = 0.0;
  double dT_du_ = 0.0;  // dT/du of the last successful trial (N/m^2)
  // Response of the openings to the slip, dv/du (-), of the last successful trial and of the
  // committed state: the predictor of the first substep from the committed slip.
  std::array<double, kPoints> dv_du_{}, dv_du_committed_{};
  // The slip direction of the committed trial (+1, -1; 0 before any), and the substep length
  // the grid had reached there (m): a trial that goes on in that direction starts with it.
  double direction_committed_ = 0.0;
  double substep_committed_ = 0.0;
  double substep_trial_ = 0.0;  // the same for the last trial (its direction: chain_sign_)
  double first_substep_ = 0.0;  // the first grid substep of the current trials (m)
  long integrated_substeps_ = 0;
  // Kept grid states (see grid_substeps), all of the direction chain_sign_ (+1 or -1) from the
  // committed slip: records 0..kept_used_ - 1 at grid indices stride_, 2 stride_, ... and the
  // tip (record kKeptStates + 1) when tip_index_ > 0. Storage is allocated once and reused.
  struct GridRecord {
    int index = 0;                                   // grid index k (-)
    GridPoint at, before;                            // grid points k and k - 1
    std::array<double, kPoints> v_max{};             // largest openings up to k (m)
    std::array<std::array<double, 2>, kPoints> u{};  // points' gradients at k (m)
  };
  std::vector<GridRecord> records_;  // kKeptStates + 2 records
  std::vector<double> internal_;     // their points' internal variables, record after record
  std::size_t n_internal_ = 0;       // internal variables per point
  PointState scratch_;               // a point state rebuilt from a record
  int kept_used_ = 0;
  int stride_ = 1;
  int tip_index_ = 0;
  double chain_sign_ = 0.0;
  // The linearisation about the committed state (linear_slip): whether there is one, whether
  // the last trial used it, its force and tangent.
  bool linearisable_ = false;
  bool linear_ = false;
  double T_committed_ = 0.0;      // N/m
  double dT_du_committed_ = 0.0;  // N/m^2
  double T_linear_ = 0.0;         // N/m
  // The points' committed slip (m, + in the pull direction), kept here so that a linearised
  // trial reads nothing of its points; and whether every point already sits at its committed
  // state (base = trial = committed, cold), so that a linearised trial need not restart them.
  double u_committed_ = 0.0;
  bool points_at_committed_ = true;
  void restart_points();  // every point back to its committed state
};

}  // namespace aspi::interface
