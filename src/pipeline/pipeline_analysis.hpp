// Pipeline analysis on PETSc: beam elements on soil springs, load stages, Newton with cut-back.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/beam_element.hpp"
#include "pipeline/node_dofs.hpp"
#include "pipeline/petsc_compat.hpp"  // mpi.h through PETSc, without OpenMPI's C++ bindings
#include "pipeline/pipeline_setup.hpp"
#include "pipeline/soil_spring.hpp"

namespace aspi::pipeline {

/// Fields along the pipe at one converged state (gathered on rank 0; empty elsewhere).
struct Profile {
  std::vector<double> x;                        ///< node chainage (m)
  std::vector<std::array<double, 3>> position;  ///< initial node position (m), global x y z
  std::vector<NodeDofs> u;                      ///< node displacements (m) and rotations (rad)
  std::vector<double> r_x, r_y, r_z;            ///< soil resistance per length at nodes (N/m)
  std::vector<double> N;                        ///< axial force, mean of adjacent elements (N)
  std::vector<double> kappa_y, kappa_z;         ///< curvatures, mean of adjacent element ends (1/m)
  std::vector<double> eps_max, eps_min;         ///< extreme fibre axial strain (m/m), total
  std::vector<double> x_element;                ///< element midpoint chainage (m)
  std::vector<double> N_element;                ///< axial force at element midpoints (N)
  std::vector<double> eps_element;              ///< centreline axial strain of elements (m/m)
  /// Largest von Mises stress over the section's fibres at the node (Pa): axial fibre stress
  /// with the hoop stress p D / (2 t) of the internal pressure.
  std::vector<double> sigma_vm;
  std::vector<double> eps_bending;            ///< bending strain (D/2) |kappa| at the node (m/m)
  std::vector<std::array<double, 3>> ground;  ///< ground displacement at the node (m), x y z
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
/// an easy increment, 1.5), -aspi_easy_iterations (4), -aspi_max_cuts (20).
class PipelineAnalysis {
 public:
  explicit PipelineAnalysis(PipelineSetup setup, MPI_Comm comm = PETSC_COMM_WORLD);
  ~PipelineAnalysis();
  PipelineAnalysis(const PipelineAnalysis&) = delete;
  PipelineAnalysis& operator=(const PipelineAnalysis&) = delete;

  /// Runs every stage. Throws core::ComputationError if an increment fails below the smallest
  /// step, std::invalid_argument for bad setup, std::runtime_error for a PETSc error.
  void run();

  const Profile& profile() const { return profile_; }  ///< last converged state (rank 0)
  const std::vector<Profile>& stage_profiles() const { return stage_profiles_; }
  /// Sets the observer of converged increments (before run()).
  void set_observer(StepObserver observer) { observer_ = std::move(observer); }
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
  void output_results(int stage, int step, double lambda, int iterations, int cuts);
  void set_loads(int stage, double lambda);
  bool trial_springs(const NodeDofs* xa, std::string& why);
  void commit_springs();
  void revert_springs();
  double tributary_length(int node) const;

  static PetscErrorCode form_function(SNES snes, Vec x, Vec f, void* ctx);
  static PetscErrorCode form_jacobian(SNES snes, Vec x, Mat A, Mat P, void* ctx);

  PipelineSetup setup_;
  MPI_Comm comm_;
  int rank_ = 0;
  double h_ = 0.0;
  ElementMatrix K_{};
  DM da_ = nullptr;
  SNES snes_ = nullptr;
  Vec X_ = nullptr, X_last_ = nullptr, F_ = nullptr, S_ = nullptr;
  Mat J_ = nullptr;
  PetscInt xs_ = 0, xm_ = 0;  // owned node range
  // Springs of the owned nodes [xs_, xs_ + xm_), per direction (null where none).
  std::vector<std::unique_ptr<SoilSpring>> axial_, lateral_, vertical_;
  std::vector<double> ground_[3];  // ground displacement of owned nodes at the current loads
  double eps0_ = 0.0;              // free axial strain at the current loads
  double dT_ = 0.0, p_ = 0.0, gf_ = 0.0;
  // The iterate the spring trial states belong to (tangents are reused for the Jacobian there).
  std::vector<NodeDofs> trial_x_;
  bool trial_valid_ = false;
  Profile profile_;
  std::vector<Profile> stage_profiles_;
  std::vector<StepRecord> history_;
  StepObserver observer_;
  // Solver knobs (PETSc options).
  PetscReal dlambda_min_ = 1e-6, growth_ = 1.5;
  PetscInt easy_iterations_ = 4, max_cuts_ = 20;
};

}  // namespace aspi::pipeline
