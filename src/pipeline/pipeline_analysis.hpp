// Pipeline analysis on PETSc: beam elements on soil springs, load stages, Newton with cut-back.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "pipeline/beam_element.hpp"
#include "pipeline/corotational_beam_element.hpp"
#include "pipeline/diagonal_blocks.hpp"
#include "pipeline/gather_to_zero.hpp"
#include "pipeline/node_dofs.hpp"
#include "pipeline/ordered_newton.hpp"
#include "pipeline/petsc_compat.hpp"  // mpi.h through PETSc, without OpenMPI's C++ bindings
#include "pipeline/pipe_beam_element.hpp"
#include "pipeline/pipeline_setup.hpp"
#include "pipeline/repeat_predictor.hpp"
#include "pipeline/soil_spring.hpp"

namespace aspi::pipeline {

/// Fields along the pipe at one converged state (gathered on rank 0; empty elsewhere).
struct Profile {
  std::vector<double> x;                        ///< node chainage (m)
  std::vector<std::array<double, 3>> position;  ///< initial node position (m), global x y z
  std::vector<NodeDofs> u;                      ///< node displacements (m) and rotations (rad)
  /// Soil resistance per length at nodes (N/m), in the node's local frame: axial, lateral,
  /// vertical (x y z of a straight pipe along +x).
  std::vector<double> r_x, r_y, r_z;
  std::vector<double> N;  ///< axial force, mean of adjacent elements (N)
  /// Curvatures v'' (lateral) and w'' (vertical) in the element frames, mean of adjacent
  /// element ends (1/m).
  std::vector<double> kappa_y, kappa_z;
  std::vector<double> eps_max, eps_min;  ///< extreme fibre axial strain (m/m), total
  std::vector<double> x_element;         ///< element midpoint chainage (m)
  std::vector<double> N_element;         ///< axial force at element midpoints (N)
  std::vector<double> eps_element;       ///< centreline axial strain of elements (m/m)
  /// Largest von Mises stress over the section's fibres at the node (Pa): axial fibre stress
  /// with the hoop stress p D / (2 t) of the internal pressure.
  std::vector<double> sigma_vm;
  std::vector<double> eps_bending;            ///< bending strain (D/2) |kappa| at the node (m/m)
  std::vector<std::array<double, 3>> ground;  ///< ground displacement at the node (m), x y z
  /// Support reactions on the held dofs of the first and last node, in the global axes of the
  /// dofs: forces (N) on ux uy uz, moments (N m) on rx ry rz, as applied by the support to the
  /// pipe (+ along the axis); 0 on free dofs.
  std::array<double, 6> reaction_start{0, 0, 0, 0, 0, 0}, reaction_end{0, 0, 0, 0, 0, 0};
  /// Chord rotation of every element (rad, >= 0): the angle between its deformed chord
  /// (x_b + u_b - x_a - u_a) and its initial one. The moderate-rotation element is valid up to
  /// kChordRotationLimit (pipeline_setup.hpp) in the fixed-frame element.
  std::vector<double> chord_rotation;
  /// Corotational geometry only (else empty): every element's largest end rotation against
  /// its corotated frame (rad, >= 0), its deformation, which kChordRotationLimit bounds there.
  std::vector<double> local_rotation;
  /// State of the interface model at nodes whose axial law is the interface section
  /// (PipeSectionSpring); all empty when no node has one, NaN at nodes with another law.
  std::vector<double> interface_shear_stress;      ///< <tau> around the section (Pa), + resisting
                                                   ///< + slip (pipe moving + relative to ground)
  std::vector<double> interface_contact_pressure;  ///< <sigma_n> (Pa), compression +
  std::vector<double> interface_void_ratio;        ///< mean of the section's points (-)
  std::vector<double> interface_plastic_slip;      ///< mean of the section's points (m)
  std::vector<double> interface_settlement;        ///< rigid pipe settlement (m), down +
};

/// One converged load increment.
struct StepRecord {
  int stage = 0, step = 0;
  int cycle = 0;               ///< the stage's load cycle (1, 2, ...), 0 outside cycles
  double lambda = 0.0;         ///< load factor within the stage (-)
  double dT = 0.0;             ///< temperature change (K)
  double pressure = 0.0;       ///< internal pressure (Pa)
  double ground_factor = 0.0;  ///< ground-movement multiplier (-)
  int newton_iterations = 0;
  int cuts = 0;                         ///< step cuts before this increment converged
  double N_max = 0.0, N_min = 0.0;      ///< extreme axial force (N)
  double eps_max = 0.0, eps_min = 0.0;  ///< extreme fibre strain (m/m)
  double ux_start = 0.0, ux_end = 0.0;  ///< axial displacement of the end nodes (m)
  double sigma_vm_max = 0.0;            ///< largest von Mises stress (Pa)
  double eps_bending_max = 0.0;         ///< largest bending strain (m/m)
  /// Support reaction forces on the held dofs of the first and last node (N), global x y z, as
  /// applied by the support to the pipe; 0 on free dofs (Profile::reaction_start).
  std::array<double, 3> reaction_start{0, 0, 0}, reaction_end{0, 0, 0};
};

/// Called after every converged increment on every rank, with the record and (on rank 0) the
/// gathered profile at that state; the app hangs progress, outputs and checkpoints here.
using StepObserver = std::function<void(const StepRecord&, const Profile&)>;

/// The analysis of one pipeline in the deal.II step style: run() sets up the mesh (DMDA 1D, 6 dof
/// per node, stencil width 1) and the system, then for every load increment assembles residual
/// and Jacobian in one element loop, solves with SNES (Newton with line search by default) and
/// records results. Soil states are committed only after convergence; a failed increment is cut.
/// Solver knobs are PETSc options under the setup's prefix: the usual -snes_*, -ksp_*, -pc_*,
/// and -aspi_dlambda_min (smallest load-factor increment, 1e-6), -aspi_growth (increase after
/// an easy increment, 1.5), -aspi_easy_iterations (4), -aspi_max_cuts (20) and
/// -aspi_extrapolate (start each increment but a stage's first from the last two converged states
/// extrapolated to the new load factor, the secant predictor, and an increment that repeats the
/// loads of an earlier stage's from that one's converged increment; true) and -aspi_max_translation
/// (longest node displacement of one Newton update, m; the pipe diameter
/// D: a longer Newton step, as where the soil's tangent softens to zero and leaves the
/// linearised pipe nearly free, is shortened to it).
class PipelineAnalysis {
 public:
  /// Thrown by run() after a requested stop (signal), once the checkpoint is written.
  struct Interrupted : std::runtime_error {
    using std::runtime_error::runtime_error;
  };
  /// Thrown by run() when the checkpoint to resume from cannot be used: unreadable, of another
  /// format, or written for other inputs (what() says which).
  struct CheckpointRefused : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
  };
  /// Thrown by the constructor when PETSc refuses the solver options (what(): PETSc's own
  /// message, e.g. an unknown type, without its traceback) or when some of the case's
  /// `petsc_options` are read by nothing (`unused`: their names as the case gives them).
  struct BadOptions : std::invalid_argument {
    BadOptions(const std::string& what, std::vector<std::string> unused_names)
        : std::invalid_argument(what), unused(std::move(unused_names)) {}
    std::vector<std::string> unused;
  };
  /// Position in the load programme: the next increment goes from `lambda` in `stage`.
  struct LoopState {
    int stage = 0;        ///< stage index (-)
    double lambda = 0.0;  ///< load factor reached within the stage (-)
    double dl = 0.0;      ///< next load-factor increment (-), 0: the stage's nominal
    int step = 0;         ///< converged increments in the stage (-)
    /// Load-factor increment of the last converged step of this stage (-); 0 before the
    /// first (the predictor extrapolates only within a stage).
    double dl_last = 0.0;
  };

  explicit PipelineAnalysis(PipelineSetup setup, MPI_Comm comm = PETSC_COMM_WORLD);
  ~PipelineAnalysis();
  PipelineAnalysis(const PipelineAnalysis&) = delete;
  PipelineAnalysis& operator=(const PipelineAnalysis&) = delete;

  /// Runs every stage. Throws core::ComputationError if an increment fails below the smallest
  /// step, std::invalid_argument for bad setup, std::runtime_error for a PETSc error.
  void run();

  const Profile& profile() const { return profile_; }  ///< last converged state (rank 0)
  /// Profiles at the end of every stage (rank 0), kept only with setup.keep_stage_profiles.
  const std::vector<Profile>& stage_profiles() const { return stage_profiles_; }
  /// Sets the observer of converged increments (before run()).
  void set_observer(StepObserver observer) { observer_ = std::move(observer); }

  // Checkpoints (pipeline_checkpoint.cpp). A checkpoint holds the committed state in global
  // node order (any rank count may resume it), the loop position, the history and an opaque
  // block of the caller (its own accumulators).
  /// Writes `file` (atomically) after an increment when `interval_s` of wall time (s) has
  /// passed since the last one (0: after every increment), at the end, and on a stop request.
  void set_checkpoint(std::string file, double interval_s);
  /// Continues from `file` instead of starting (before run()); throws std::invalid_argument
  /// when it is unreadable or belongs to another mesh or load programme.
  void resume_from(std::string file);
  /// Polled after every increment (ranks agree by a reduction); true stops the run: the
  /// checkpoint is written and run() throws Interrupted.
  void set_stop_request(std::function<bool()> stop_requested) {
    stop_requested_ = std::move(stop_requested);
  }
  /// The caller's block in the checkpoint: `save` gives it at every write (rank 0), `load`
  /// receives it on resume (every rank).
  void set_checkpoint_extra(std::function<std::string()> save,
                            std::function<void(const std::string&)> load) {
    extra_save_ = std::move(save);
    extra_load_ = std::move(load);
  }
  bool resumed() const { return resumed_; }  ///< run() continued from a checkpoint
  /// Stops as on a request after `n` converged increments of this run (n < 0: no limit), e.g.
  /// to fit a long analysis into batch-queue slots; --resume continues it.
  void set_max_increments(int n) { max_increments_ = n; }
  const std::vector<StepRecord>& history() const { return history_; }
  const SoilSpring* axial_spring(int node) const;  ///< owned node's axial spring, or nullptr
  double element_length() const { return h_; }
  int rank() const { return rank_; }

 private:
  void setup_mesh();
  void setup_system();
  /// Residual (f != null) and Jacobian (P != null) at x from one element loop.
  PetscErrorCode assemble(Vec x, Vec f, Mat P);
  /// Solves one increment to the loads of (stage, lambda); returns SNES iterations or -1.
  int solve_step(int stage, double lambda);
  void impose_held_dofs();  ///< the held dofs of the owned end nodes to their values in X_
  void output_results(int stage, int step, double lambda, int iterations, int cuts);
  void write_checkpoint(const LoopState& at);
  LoopState read_checkpoint();          ///< every rank refuses the file if any rank does
  LoopState read_checkpoint_content();  ///< this rank's part: reads, checks and restores
  /// After a converged increment: checkpoint when due or asked; true when the run must stop.
  bool checkpoint_after_step(const LoopState& at);
  /// (temperature change K, pressure Pa, ground factor -) at load factor lambda of a stage.
  std::array<double, 3> step_loads(int stage, double lambda) const;
  void set_loads(int stage, double lambda);
  bool trial_springs(const NodeDofs* xa, std::string& why);
  void commit_springs();
  void revert_springs();
  double tributary_length(int node) const;
  bool is_fixed(PetscInt node, int c) const;  ///< dof c of `node` prescribed (setup_.prescribed)
  /// The interface state of the owned nodes into I_ and to rank 0 (Profile::interface_*).
  void interface_results(Profile& p);

  // Pipe elements (pipeline_elements.cpp).
  void setup_elements();  ///< node positions and frames, elements, section, fibre states
  /// Element internal forces (into fa, if not null) and tangents (into P, if not null) at the
  /// ghosted iterate xa; computes the trial fibre states from the committed ones.
  PetscErrorCode assemble_elements(const NodeDofs* xa, NodeDofs* fa, Mat P);
  void commit_elements();  ///< trial fibre states of the converged iterate become committed
  /// False, with the node in `why`, when an owned node's rotation is beyond the corotational
  /// element's range (always true for the other geometries).
  bool rotations_in_range(const NodeDofs* xa, std::string& why) const;
  /// Section results at one end of an element (xi = 0 or 1).
  struct ElementEndResult {
    double N = 0.0;          ///< axial force (N), tension +
    double eps_axial = 0.0;  ///< centreline axial strain (m/m)
    double kappa_v = 0.0;    ///< lateral curvature v'' in the element frame (1/m)
    double kappa_w = 0.0;    ///< vertical curvature w'' in the element frame (1/m)
    double sigma_vm = 0.0;   ///< largest fibre von Mises stress with the hoop stress (Pa)
  };
  /// Results of one element, the block of E_ that PETSc gathers as plain doubles.
  struct ElementResult {
    ElementEndResult end[2];      ///< at xi = 0 and xi = 1
    double N_mid = 0.0;           ///< axial force at the midpoint (N)
    double eps_mid = 0.0;         ///< centreline axial strain at the midpoint (m/m)
    double local_rotation = 0.0;  ///< corotational element's local rotation (rad), 0 otherwise
  };
  /// Extremes of one converged state over the pipe, broadcast from rank 0 as plain doubles.
  struct StepExtremes {
    double N_max = 0.0, N_min = 0.0;      ///< axial force (N)
    double eps_max = 0.0, eps_min = 0.0;  ///< extreme fibre strain (m/m)
    double ux_start = 0.0, ux_end = 0.0;  ///< axial displacement of the end nodes (m)
    double sigma_vm_max = 0.0;            ///< largest von Mises stress (Pa)
    double eps_bending_max = 0.0;         ///< largest bending strain (m/m)
  };
  /// Results of the owned elements at X_ into E_ (one ElementResult per element, at its first
  /// node's slot).
  void element_results();
  static constexpr int kElementResults = sizeof(ElementResult) / sizeof(double);
  static_assert(std::is_trivially_copyable_v<ElementResult> &&
                    sizeof(ElementResult) == kElementResults * sizeof(double),
                "ElementResult travels through PETSc as plain doubles");
  static constexpr int kStepExtremes = sizeof(StepExtremes) / sizeof(double);

  // Element state for checkpoints: committed fibre states of element e (global index) while e
  // is held on this rank (e_begin_ <= e < e_end_: the owned elements and the ghost ones).
  int element_state_size() const;  ///< doubles per element (0 for an elastic section)
  void save_element(PetscInt e, std::vector<double>& out) const;
  void restore_element(PetscInt e, const double*& in);

  static PetscErrorCode form_function(SNES snes, Vec x, Vec f, void* ctx);
  static PetscErrorCode form_jacobian(SNES snes, Vec x, Mat A, Mat P, void* ctx);

  PipelineSetup setup_;
  MPI_Comm comm_;
  int rank_ = 0;
  double h_ = 0.0;
  ElementMatrix K_{};
  // Geometry: chainage positions of all nodes, their local frames (rows: axial, lateral,
  // vertical), the elements e_begin_ <= e < e_end_ that touch owned nodes.
  std::vector<Eigen::Vector3d> node_position_;
  std::vector<Frame> node_frame_;
  PetscInt e_begin_ = 0, e_end_ = 0;
  std::vector<PipeBeamElement> elements_;
  std::vector<CorotationalBeamElement> corotational_;  // the same elements, corotational only
  FibreSection section_;
  std::vector<FibreState> fibres_committed_, fibres_trial_;  // kPoints * fibres per element
  double sigma_h_ = 0.0;                                     // hoop stress (Pa)
  Vec E_ = nullptr;                                          // element results (owned)
  // Elastic linear pipe: f = K u + eps0 g with constant K and g per element, shared by
  // consecutive elements of equal length and frame (a straight run has one).
  bool constant_stiffness_ = false;
  std::vector<Matrix12, Eigen::aligned_allocator<Matrix12>> K_table_;
  std::vector<Vector12, Eigen::aligned_allocator<Vector12>> g_table_;
  std::vector<int> K_index_;  // per held element
  DM da_ = nullptr;
  SNES snes_ = nullptr;
  OrderedNewton ordered_newton_;  // context of the line search and convergence test
  Vec X_ = nullptr, X_last_ = nullptr, F_ = nullptr, S_ = nullptr;
  Vec X_prev_ = nullptr;      // the converged state before X_last_'s (the predictor's secant)
  std::string last_failure_;  // why the last increment failed to converge (for the diagnosis)
  PetscBool extrapolate_ = PETSC_TRUE;  // -aspi_extrapolate: the predictors below and the secant
  RepeatPredictor repeats_;             // increments of earlier steps, for the repeated ones
  Mat J_ = nullptr;
  DiagonalBlocks diagonal_;   // J_'s node-diagonal blocks, for the springs' in-place addition
  Mat K_elements_ = nullptr;  // the elastic linear pipe's element stiffness, assembled once
  PetscInt xs_ = 0, xm_ = 0;  // owned node range
  // Springs of the owned nodes [xs_, xs_ + xm_), per direction (null where none).
  std::vector<std::unique_ptr<SoilSpring>> axial_, lateral_, vertical_;
  std::vector<double> ground_[3];  // ground displacement of owned nodes at the current loads
  double eps0_ = 0.0;              // free axial strain at the current loads
  double dT_ = 0.0, p_ = 0.0, gf_ = 0.0;
  // The iterate the spring trial states belong to (tangents are reused for the Jacobian there).
  std::vector<NodeDofs> trial_x_;
  bool trial_valid_ = false;
  // Support reactions (N, N m) of the held dofs at the owned end nodes, [start 6, end 6], from
  // the last residual evaluation (the converged iterate after solve_step).
  std::array<double, 12> reaction_{};
  Vec I_ = nullptr;  // interface state of the owned nodes (kInterfaceResults per node)
  // Each step's results to rank 0, one kept scatter per layout (nodes, elements, interface).
  GatherToZero gather_nodes_, gather_elements_, gather_interface_;
  int has_interface_ = -1;  // some rank holds an interface spring (-1: not yet known)
  static constexpr int kInterfaceResults = 5;
  Profile profile_;
  std::vector<Profile> stage_profiles_;
  std::vector<StepRecord> history_;
  StepObserver observer_;
  std::string checkpoint_file_, resume_file_;
  double checkpoint_interval_s_ = 0.0;
  double last_checkpoint_s_ = 0.0;  // wall-clock seconds (steady) of the last write
  std::function<bool()> stop_requested_;
  std::function<std::string()> extra_save_;
  std::function<void(const std::string&)> extra_load_;
  bool resumed_ = false;
  int max_increments_ = -1, increments_ = 0;  // limit and count of this run's increments
  // Solver knobs (PETSc options).
  PetscReal dlambda_min_ = 1e-6, growth_ = 1.5;
  PetscInt easy_iterations_ = 4, max_cuts_ = 20;
};

}  // namespace aspi::pipeline
