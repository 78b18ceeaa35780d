// Pipeline analysis on PETSc: DMDA mesh, one element loop for residual and Jacobian, SNES load
// stepping with cut-back, and the fields along the pipe (checked against docs/theory.md section 7).
#include "pipeline/pipeline_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>

#include "core/errors.hpp"
#include "pipeline/gather_to_zero.hpp"

namespace aspi::pipeline {

namespace {

PetscScalar& dof(NodeDofs& n, int c) { return reinterpret_cast<PetscScalar*>(&n)[c]; }
PetscScalar dof(const NodeDofs& n, int c) { return reinterpret_cast<const PetscScalar*>(&n)[c]; }

}  // namespace

PipelineAnalysis::PipelineAnalysis(PipelineSetup setup, MPI_Comm comm)
    : setup_(std::move(setup)), comm_(comm) {
  setup_.validate();
  MPI_Comm_rank(comm_, &rank_);
}

PipelineAnalysis::~PipelineAnalysis() {
  // Destruction must not throw: PETSc errors here are ignored.
  if (snes_) SNESDestroy(&snes_);
  if (J_) MatDestroy(&J_);
  if (K_elements_) MatDestroy(&K_elements_);
  if (X_) VecDestroy(&X_);
  if (X_last_) VecDestroy(&X_last_);
  if (X_prev_) VecDestroy(&X_prev_);
  if (F_) VecDestroy(&F_);
  if (S_) VecDestroy(&S_);
  if (E_) VecDestroy(&E_);
  if (I_) VecDestroy(&I_);
  if (da_) DMDestroy(&da_);
}

const SoilSpring* PipelineAnalysis::axial_spring(int node) const {
  if (node < xs_ || node >= xs_ + xm_) return nullptr;
  return axial_[node - xs_].get();
}

double PipelineAnalysis::tributary_length(int node) const {
  return (node == 0 || node == setup_.elements) ? 0.5 * h_ : h_;
}

void PipelineAnalysis::run() {
  setup_mesh();
  setup_system();
  LoopState at;
  if (!resume_file_.empty()) at = read_checkpoint();
  // Stages whose loads a later stage repeats step for step: their steps' increments are kept
  // for the repeated steps' predictor.
  const int n_stages = static_cast<int>(setup_.stages.size());
  std::vector<bool> repeated_later(setup_.stages.size(), false);
  for (int s = 0; s < n_stages; ++s)
    for (int t = s + 1; t < n_stages && !repeated_later[s]; ++t)
      repeated_later[s] = setup_.stages[t].steps == setup_.stages[s].steps &&
                          step_loads(t, 0.0) == step_loads(s, 0.0) &&
                          step_loads(t, 1.0) == step_loads(s, 1.0);
  while (at.stage < n_stages) {
    const LoadStage& stage = setup_.stages[at.stage];
    const double dl_nominal = 1.0 / stage.steps;
    if (!(at.dl > 0.0)) at.dl = dl_nominal;
    int cuts = 0;
    while (at.lambda < 1.0) {
      double target = std::min(1.0, at.lambda + at.dl);
      if (1.0 - target < 1e-9) target = 1.0;
      petsc_check(VecCopy(X_, X_last_), "VecCopy");
      // Predictor: a step that repeats an earlier stage's step takes that step's increment;
      // otherwise the secant x = x_n + r (x_n - x_{n-1}), r the ratio of the load increments,
      // entry by entry (the same arithmetic on any number of ranks). The held dofs are imposed
      // anew.
      const StepLoads loads{step_loads(at.stage, at.lambda), step_loads(at.stage, target)};
      const bool repeated = extrapolate_ && repeats_.predict(loads, X_);
      if (!repeated && extrapolate_ && at.dl_last > 0.0) {
        const double r = (target - at.lambda) / at.dl_last;
        petsc_check(VecAXPBY(X_, -r, 1.0 + r, X_prev_), "VecAXPBY");
      }
      const int iterations = solve_step(at.stage, target);
      if (iterations >= 0) {
        commit_springs();
        if (extrapolate_ && repeated_later[at.stage]) repeats_.store(loads, X_, X_last_);
        petsc_check(VecCopy(X_last_, X_prev_), "VecCopy");
        at.dl_last = target - at.lambda;
        at.lambda = target;
        output_results(at.stage, ++at.step, at.lambda, iterations, cuts);
        cuts = 0;
        if (iterations <= easy_iterations_) at.dl = std::min(at.dl * growth_, dl_nominal);
        LoopState next = at;
        if (at.lambda >= 1.0) next = LoopState{at.stage + 1};
        if (checkpoint_after_step(next))
          throw Interrupted("stopped on request after stage '" + stage.name + "' step " +
                            std::to_string(at.step) + "; the checkpoint is " + checkpoint_file_);
        continue;
      }
      // Not converged: back to the last converged state, half the increment.
      petsc_check(VecCopy(X_last_, X_), "VecCopy");
      revert_springs();
      const double dl_failed = at.dl;
      at.dl *= 0.5;
      ++cuts;
      if (at.dl < dlambda_min_ || cuts > max_cuts_) {
        // Which criterion stopped it, and what Newton said on the last try.
        std::ostringstream why;
        why.precision(3);
        why << "the increment from load factor " << at.lambda << " by " << dl_failed
            << " did not converge (" << last_failure_ << "); after " << cuts
            << (cuts == 1 ? " cut" : " cuts")
            << (at.dl < dlambda_min_ ? " the next increment would be below -aspi_dlambda_min = "
                                     : " the most step cuts, -aspi_max_cuts = ");
        if (at.dl < dlambda_min_)
          why << dlambda_min_;
        else
          why << max_cuts_;
        throw core::ComputationError(
            "pipeline stage '" + stage.name + "' step " + std::to_string(at.step + 1), why.str());
      }
    }  // while (lambda < 1)
    if (setup_.keep_stage_profiles) stage_profiles_.push_back(profile_);
    at = LoopState{at.stage + 1};
  }  // while (stages)
}

void PipelineAnalysis::setup_mesh() {
  const PetscInt n_nodes = setup_.elements + 1;
  h_ = setup_.length / setup_.elements;
  petsc_check(DMDACreate1d(comm_, DM_BOUNDARY_NONE, n_nodes, kDofsPerNode, 1, nullptr, &da_),
              "DMDACreate1d");
  petsc_check(DMSetUp(da_), "DMSetUp");
  const char* names[kDofsPerNode] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  for (int c = 0; c < kDofsPerNode; ++c)
    petsc_check(DMDASetFieldName(da_, c, names[c]), "DMDASetFieldName");
  petsc_check(DMDAGetCorners(da_, &xs_, nullptr, nullptr, &xm_, nullptr, nullptr),
              "DMDAGetCorners");
  K_ = beam_stiffness(setup_.pipe, h_);
  axial_.resize(xm_);
  lateral_.resize(xm_);
  vertical_.resize(xm_);
  for (int c = 0; c < 3; ++c) ground_[c].assign(xm_, 0.0);
  for (PetscInt i = xs_; i < xs_ + xm_; ++i) {
    const double x = i * h_;
    if (setup_.axial) axial_[i - xs_] = setup_.axial(x);
    if (setup_.lateral) lateral_[i - xs_] = setup_.lateral(x);
    if (setup_.vertical) vertical_[i - xs_] = setup_.vertical(x);
  }
  trial_x_.assign(xm_, NodeDofs{});
  setup_elements();
}

namespace {

/// A PETSc error handler that keeps the first message of an error (in the std::string at `ctx`)
/// and returns the error code instead of printing a traceback.
PetscErrorCode keep_first_petsc_message(MPI_Comm, int, const char*, const char*, PetscErrorCode n,
                                        PetscErrorType p, const char* message, void* ctx) {
  auto* kept = static_cast<std::string*>(ctx);
  if (p == PETSC_ERROR_INITIAL && kept->empty() && message) *kept = message;
  return n;
}

}  // namespace

void PipelineAnalysis::setup_system() {
  petsc_check(DMCreateGlobalVector(da_, &X_), "DMCreateGlobalVector");
  petsc_check(VecDuplicate(X_, &X_last_), "VecDuplicate");
  petsc_check(VecDuplicate(X_, &X_prev_), "VecDuplicate");
  petsc_check(VecZeroEntries(X_prev_), "VecZeroEntries");
  petsc_check(VecDuplicate(X_, &F_), "VecDuplicate");
  petsc_check(VecDuplicate(X_, &S_), "VecDuplicate");
  petsc_check(VecZeroEntries(X_), "VecZeroEntries");
  // Block matrix of 6 x 6 node blocks (the DMDA cannot make one in 1D): node i couples with
  // i - 1, i and i + 1, and a 1D DMDA numbers nodes in their natural order, so block row i is
  // node i. Blocked insertion and the block LU kernels are several times faster than scalar AIJ.
  petsc_check(MatCreateBAIJ(comm_, kDofsPerNode, kDofsPerNode * xm_, kDofsPerNode * xm_,
                            PETSC_DETERMINE, PETSC_DETERMINE, 3, nullptr, 1, nullptr, &J_),
              "MatCreateBAIJ");
  petsc_check(MatSetOption(J_, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE), "MatSetOption");

  petsc_check(SNESCreate(comm_, &snes_), "SNESCreate");
  petsc_check(SNESSetDM(snes_, da_), "SNESSetDM");
  petsc_check(SNESSetFunction(snes_, F_, form_function, this), "SNESSetFunction");
  petsc_check(SNESSetJacobian(snes_, J_, J_, form_jacobian, this), "SNESSetJacobian");
  const char* prefix = setup_.options_prefix.empty() ? nullptr : setup_.options_prefix.c_str();
  if (prefix) petsc_check(SNESSetOptionsPrefix(snes_, prefix), "SNESSetOptionsPrefix");
  // The case's options enter the global database only while this solver reads it, so that
  // they never leak into another analysis of the same process.
  std::vector<std::string> case_options;
  for (const auto& [name, value] : setup_.petsc_options) {
    const std::string option = "-" + setup_.options_prefix + name;
    PetscBool given = PETSC_FALSE;
    petsc_check(PetscOptionsHasName(nullptr, nullptr, option.c_str(), &given), "options");
    if (given) continue;
    petsc_check(
        PetscOptionsSetValue(nullptr, option.c_str(), value.empty() ? nullptr : value.c_str()),
        "PetscOptionsSetValue");
    case_options.push_back(option);
  }
  // Defaults that suit a banded beam system; every one can be overridden by options.
  petsc_check(SNESSetType(snes_, SNESNEWTONLS), "SNESSetType");
  // Line search and convergence test on norms summed in node order: one rank and several take
  // the same steps (PETSc's bt line search rounds its reductions by partition).
  ordered_newton_.block = kDofsPerNode;
  ordered_newton_.translations = 3;
  petsc_check(use_ordered_newton(snes_, &ordered_newton_), "use_ordered_newton");
  // Residuals are nodal forces (N) and moments (N m): atol 1e-6 is far below engineering
  // interest and well above round-off for kilometre pipes.
  petsc_check(SNESSetTolerances(snes_, 1e-6, 1e-10, 1e-12, 50, 10000), "SNESSetTolerances");
  KSP ksp;
  PC pc;
  petsc_check(SNESGetKSP(snes_, &ksp), "SNESGetKSP");
  petsc_check(KSPSetType(ksp, KSPPREONLY), "KSPSetType");
  petsc_check(KSPGetPC(ksp, &pc), "KSPGetPC");
  petsc_check(PCSetType(pc, PCLU), "PCSetType");
  int size = 1;
  MPI_Comm_size(comm_, &size);
  // A chain of nodes is banded in its natural order, so its LU has no fill beyond the band and
  // costs O(nodes). On several ranks every rank gathers the matrix and factors it so (redundant
  // LU): for the few ranks of a workstation that is several times faster than a distributed
  // factorisation (MUMPS, -pc_type lu -pc_factor_mat_solver_type mumps), and the ranks do the
  // same arithmetic as one.
  PC factor_pc = pc;
  if (size > 1) {
    petsc_check(PCSetType(pc, PCREDUNDANT), "PCSetType");
    KSP inner;
    petsc_check(PCRedundantGetKSP(pc, &inner), "PCRedundantGetKSP");
    petsc_check(KSPSetType(inner, KSPPREONLY), "KSPSetType");
    petsc_check(KSPGetPC(inner, &factor_pc), "KSPGetPC");
    petsc_check(PCSetType(factor_pc, PCLU), "PCSetType");
  }
  petsc_check(PCFactorSetMatOrderingType(factor_pc, MATORDERINGNATURAL), "PCFactorSetOrdering");
  // PETSc's message for a refused option (an unknown type), without the traceback its default
  // handler prints.
  std::string refused;
  petsc_check(PetscPushErrorHandler(keep_first_petsc_message, &refused), "PetscPushErrorHandler");
  const PetscErrorCode from_options = SNESSetFromOptions(snes_);
  PetscPopErrorHandler();
  if (from_options != kPetscOk) {
    for (const std::string& option : case_options) PetscOptionsClearValue(nullptr, option.c_str());
    throw BadOptions(refused.empty() ? "PETSc refused the solver options" : refused, {});
  }
  PetscBool set = PETSC_FALSE;
  petsc_check(PetscOptionsGetReal(nullptr, prefix, "-aspi_dlambda_min", &dlambda_min_, &set),
              "options");
  petsc_check(PetscOptionsGetReal(nullptr, prefix, "-aspi_growth", &growth_, &set), "options");
  petsc_check(PetscOptionsGetInt(nullptr, prefix, "-aspi_easy_iterations", &easy_iterations_, &set),
              "options");
  petsc_check(PetscOptionsGetInt(nullptr, prefix, "-aspi_max_cuts", &max_cuts_, &set), "options");
  petsc_check(PetscOptionsGetBool(nullptr, prefix, "-aspi_extrapolate", &extrapolate_, &set),
              "options");
  ordered_newton_.max_translation = setup_.pipe.D;
  petsc_check(PetscOptionsGetReal(nullptr, prefix, "-aspi_max_translation",
                                  &ordered_newton_.max_translation, &set),
              "options");
  // A case option that nothing above read has no effect (a typo such as snes_rtoll, or one
  // that PETSc reads only later, after the case's options are gone).
  std::vector<std::string> unused;
  for (const std::string& option : case_options) {
    PetscBool used = PETSC_FALSE;
    // (PETSc keeps option names without the leading '-'.)
    petsc_check(PetscOptionsUsed(nullptr, option.c_str() + 1, &used), "PetscOptionsUsed");
    if (!used) unused.push_back(option.substr(1 + setup_.options_prefix.size()));
  }
  for (const std::string& option : case_options)
    petsc_check(PetscOptionsClearValue(nullptr, option.c_str()), "PetscOptionsClearValue");
  if (!unused.empty()) {
    std::string names;
    for (const std::string& n : unused) names += (names.empty() ? "" : ", ") + n;
    throw BadOptions("no PETSc solver reads " + names, unused);
  }
  if (!(dlambda_min_ > 0.0) || !(growth_ >= 1.0))
    throw std::invalid_argument("-aspi_dlambda_min must be > 0 and -aspi_growth >= 1");
  if (!(ordered_newton_.max_translation > 0.0))
    throw std::invalid_argument("-aspi_max_translation must be > 0 (m)");
}

std::array<double, 3> PipelineAnalysis::step_loads(int stage, double lambda) const {
  const LoadStage zero;
  const LoadStage& a = stage > 0 ? setup_.stages[stage - 1] : zero;
  const LoadStage& b = setup_.stages[stage];
  return {a.dT + lambda * (b.dT - a.dT), a.pressure + lambda * (b.pressure - a.pressure),
          a.ground_factor + lambda * (b.ground_factor - a.ground_factor)};
}

void PipelineAnalysis::set_loads(int stage, double lambda) {
  const std::array<double, 3> loads = step_loads(stage, lambda);
  dT_ = loads[0];
  p_ = loads[1];
  gf_ = loads[2];
  eps0_ = setup_.pipe.free_strain(dT_, p_);
  sigma_h_ = setup_.pipe.hoop_stress(p_);
  for (PetscInt i = xs_; i < xs_ + xm_; ++i) {
    const std::array<double, 3> g = setup_.ground.at(i * h_, gf_);
    for (int c = 0; c < 3; ++c) ground_[c][i - xs_] = g[c];
  }
  trial_valid_ = false;
}

bool PipelineAnalysis::trial_springs(const NodeDofs* xa, std::string& why) {
  if (trial_valid_ &&
      std::memcmp(trial_x_.data(), xa + xs_, sizeof(NodeDofs) * static_cast<size_t>(xm_)) == 0)
    return true;
  trial_valid_ = false;
  for (PetscInt i = xs_; i < xs_ + xm_; ++i) {
    const PetscInt k = i - xs_;
    SoilSpring* springs[3] = {axial_[k].get(), lateral_[k].get(), vertical_[k].get()};
    // Springs act in the node's local frame (axial, lateral, vertical), as the ground movement.
    const Eigen::Vector3d d = node_frame_[i] * Eigen::Vector3d(xa[i].ux, xa[i].uy, xa[i].uz);
    for (int c = 0; c < 3; ++c) {
      if (!springs[c]) continue;
      if (!springs[c]->trial(d[c] - ground_[c][k], why)) {
        why = "node " + std::to_string(i) + ": " + why;
        return false;
      }
    }
  }
  std::memcpy(trial_x_.data(), xa + xs_, sizeof(NodeDofs) * static_cast<size_t>(xm_));
  trial_valid_ = true;
  return true;
}

void PipelineAnalysis::commit_springs() {
  for (PetscInt k = 0; k < xm_; ++k)
    for (auto* s : {axial_[k].get(), lateral_[k].get(), vertical_[k].get()})
      if (s) s->update();
  commit_elements();  // the pipe's fibre states commit with the soil
}

void PipelineAnalysis::revert_springs() {
  for (PetscInt k = 0; k < xm_; ++k)
    for (auto* s : {axial_[k].get(), lateral_[k].get(), vertical_[k].get()})
      if (s) s->revert();
  trial_valid_ = false;
}

PetscErrorCode PipelineAnalysis::assemble(Vec x, Vec f, Mat P) {
  PetscFunctionBeginUser;
  Vec xl;
  const NodeDofs* xa;
  PetscCall(DMGetLocalVector(da_, &xl));
  PetscCall(DMGlobalToLocalBegin(da_, x, INSERT_VALUES, xl));
  PetscCall(DMGlobalToLocalEnd(da_, x, INSERT_VALUES, xl));
  PetscCall(DMDAVecGetArrayRead(da_, xl, &xa));

  // Soil springs and the elements' range first: a failed integration or a rotation beyond the
  // corotational element's range anywhere is a domain error for every rank.
  std::string why;
  const int local_fail = trial_springs(xa, why) && rotations_in_range(xa, why) ? 0 : 1;
  int any_fail = 0;
  PetscCallMPI(MPI_Allreduce(&local_fail, &any_fail, 1, MPI_INT, MPI_MAX, comm_));
  if (any_fail) {
    if (local_fail) PetscCall(PetscInfo(snes_, "trial state refused: %s\n", why.c_str()));
    if (f) PetscCall(SNESSetFunctionDomainError(snes_));
    if (f) PetscCall(VecSet(f, PETSC_INFINITY));  // no half-assembled residual to the line search
    if (P && !f) PetscCall(SNESSetJacobianDomainError(snes_));
    PetscCall(DMDAVecRestoreArrayRead(da_, xl, &xa));
    PetscCall(DMRestoreLocalVector(da_, &xl));
    PetscFunctionReturn(0);
  }

  NodeDofs* fa = nullptr;
  if (f) {
    PetscCall(VecZeroEntries(f));
    PetscCall(DMDAVecGetArray(da_, f, &fa));
  }
  if (f) reaction_.fill(0.0);  // assemble_elements and the springs below add to it

  // Elements touching an owned node (the ghost element on each side included); each rank adds
  // only to its own rows, so every row is assembled exactly once. The elastic linear pipe's
  // element stiffness is constant: assembled once, then copied (same pattern, values only), row
  // by row as the node blocks are added below once the pattern is known.
  const bool in_place = P && diagonal_.located();
  if (P && constant_stiffness_) {
    if (!K_elements_) {
      PetscCall(MatZeroEntries(P));
      PetscCall(assemble_elements(xa, nullptr, P));
      PetscCall(MatAssemblyBegin(P, MAT_FINAL_ASSEMBLY));
      PetscCall(MatAssemblyEnd(P, MAT_FINAL_ASSEMBLY));
      PetscCall(MatDuplicate(P, MAT_COPY_VALUES, &K_elements_));
    } else if (!in_place) {
      PetscCall(MatCopy(K_elements_, P, SAME_NONZERO_PATTERN));
    }
  } else if (P) {
    PetscCall(MatZeroEntries(P));
  }
  PetscCall(assemble_elements(xa, fa, constant_stiffness_ ? nullptr : P));

  // Springs (lumped on tributary lengths) and held dofs of the owned nodes. A held dof's row is
  // x - x_prescribed (identity in the Jacobian); what the pipe and soil would leave unbalanced
  // there is the support reaction.
  if (in_place) PetscCall(diagonal_.begin(P, constant_stiffness_ ? K_elements_ : nullptr));
  for (PetscInt i = xs_; i < xs_ + xm_; ++i) {
    const PetscInt k = i - xs_;
    const double l = tributary_length(static_cast<int>(i));
    const SoilSpring* springs[3] = {axial_[k].get(), lateral_[k].get(), vertical_[k].get()};
    // Local spring forces and tangents rotated to the global dofs: f = R^T r, K = R^T k R.
    const Frame& R = node_frame_[i];
    Eigen::Vector3d r_l = Eigen::Vector3d::Zero(), k_l = Eigen::Vector3d::Zero();
    for (int c = 0; c < 3; ++c)
      if (springs[c]) {
        r_l[c] = l * springs[c]->resistance();
        k_l[c] = l * springs[c]->tangent();
      }
    const Eigen::Vector3d r_g = R.transpose() * r_l;
    const Eigen::Matrix3d k_g = R.transpose() * k_l.asDiagonal() * R;
    PetscScalar block[kDofsPerNode * kDofsPerNode] = {};  // node block, row-major
    for (int c = 0; c < kDofsPerNode; ++c) {
      if (is_fixed(i, c)) {
        const bool end = i == setup_.elements;
        if (fa) dof(fa[i], c) = dof(xa[i], c) - setup_.prescribed(end, c, gf_);
        if (fa && c < 3) reaction_[6 * end + c] += r_g[c];
        block[c * kDofsPerNode + c] = 1.0;
        continue;
      }
      if (c >= 3) continue;
      if (fa) dof(fa[i], c) += r_g[c];
      for (int j = 0; j < 3; ++j) block[c * kDofsPerNode + j] = k_g(c, j);
    }
    if (in_place)
      diagonal_.add(k, block);
    else if (P)
      PetscCall(MatSetValuesBlocked(P, 1, &i, 1, &i, block, ADD_VALUES));
  }  // for owned nodes
  if (in_place) PetscCall(diagonal_.end());

  if (fa) PetscCall(DMDAVecRestoreArray(da_, f, &fa));
  if (P) {
    PetscCall(MatAssemblyBegin(P, MAT_FINAL_ASSEMBLY));
    PetscCall(MatAssemblyEnd(P, MAT_FINAL_ASSEMBLY));
    // The pattern is final now: later assemblies add the node blocks in place.
    if (!diagonal_.located()) PetscCall(diagonal_.locate(P, kDofsPerNode));
  }
  PetscCall(DMDAVecRestoreArrayRead(da_, xl, &xa));
  PetscCall(DMRestoreLocalVector(da_, &xl));
  PetscFunctionReturn(0);
}

PetscErrorCode PipelineAnalysis::form_function(SNES, Vec x, Vec f, void* ctx) {
  PetscFunctionBeginUser;
  PetscCall(static_cast<PipelineAnalysis*>(ctx)->assemble(x, f, nullptr));
  PetscFunctionReturn(0);
}

PetscErrorCode PipelineAnalysis::form_jacobian(SNES, Vec x, Mat A, Mat P, void* ctx) {
  PetscFunctionBeginUser;
  PetscCall(static_cast<PipelineAnalysis*>(ctx)->assemble(x, nullptr, P));
  if (A != P) {
    PetscCall(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
    PetscCall(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
  }
  PetscFunctionReturn(0);
}

void PipelineAnalysis::impose_held_dofs() {
  NodeDofs* xa;
  petsc_check(DMDAVecGetArray(da_, X_, &xa), "DMDAVecGetArray");
  for (const PetscInt node : {PetscInt{0}, static_cast<PetscInt>(setup_.elements)}) {
    if (node < xs_ || node >= xs_ + xm_) continue;
    for (int c = 0; c < kDofsPerNode; ++c)
      if (is_fixed(node, c)) dof(xa[node], c) = setup_.prescribed(node == setup_.elements, c, gf_);
  }
  petsc_check(DMDAVecRestoreArray(da_, X_, &xa), "DMDAVecRestoreArray");
}

int PipelineAnalysis::solve_step(int stage, double lambda) {
  set_loads(stage, lambda);
  // The held dofs start at their values: Newton then removes the force imbalance of the end
  // movement, rather than weighing a movement residual (m, rad) against forces in its norm.
  impose_held_dofs();
  petsc_check(SNESSolve(snes_, nullptr, X_), "SNESSolve");
  SNESConvergedReason reason;
  PetscInt iterations = 0;
  petsc_check(SNESGetConvergedReason(snes_, &reason), "SNESGetConvergedReason");
  petsc_check(SNESGetIterationNumber(snes_, &iterations), "SNESGetIterationNumber");
  if (reason <= 0) {
    last_failure_ = std::string("Newton: ") + SNESConvergedReasons[reason] + " after " +
                    std::to_string(iterations) + " iterations";
    return -1;
  }
  // Make sure the spring trial states belong to the converged iterate before they are committed
  // (a no-op when the last residual was evaluated there, the usual case).
  petsc_check(assemble(X_, F_, nullptr), "assemble");
  if (!trial_valid_) {
    last_failure_ = "a soil spring refused the converged state";
    return -1;
  }
  return static_cast<int>(iterations);
}

void PipelineAnalysis::output_results(int stage, int step, double lambda, int iterations,
                                      int cuts) {
  // Soil resistances of the owned nodes into S, then everything to rank 0.
  NodeDofs* sa;
  petsc_check(DMDAVecGetArray(da_, S_, &sa), "DMDAVecGetArray");
  for (PetscInt i = xs_; i < xs_ + xm_; ++i) {
    const PetscInt k = i - xs_;
    const SoilSpring* springs[3] = {axial_[k].get(), lateral_[k].get(), vertical_[k].get()};
    for (int c = 0; c < kDofsPerNode; ++c)
      dof(sa[i], c) = (c < 3 && springs[c]) ? springs[c]->resistance() : 0.0;
  }
  petsc_check(DMDAVecRestoreArray(da_, S_, &sa), "DMDAVecRestoreArray");
  const std::vector<double> x_all = gather_nodes_(X_), s_all = gather_nodes_(S_);
  // Element results (section forces, strains, fibre von Mises stress) to rank 0 as well.
  element_results();
  const std::vector<double> e_all = gather_elements_(E_);

  StepRecord rec;
  rec.stage = stage;
  rec.cycle = setup_.stages[stage].cycle;
  rec.step = step;
  rec.lambda = lambda;
  rec.dT = dT_;
  rec.pressure = p_;
  rec.ground_factor = gf_;
  rec.newton_iterations = iterations;
  rec.cuts = cuts;
  StepExtremes extremes;
  static_assert(sizeof(StepExtremes) == kStepExtremes * sizeof(double), "plain doubles");
  static_assert(sizeof(ElementResult) == kElementResults * sizeof(double), "plain doubles");
  // The support reactions live on the ranks that own the end nodes (zeros elsewhere): summed
  // onto every rank, for the profile (rank 0) and the step record (all).
  std::array<double, 12> reaction{};
  MPI_Allreduce(reaction_.data(), reaction.data(), 12, MPI_DOUBLE, MPI_SUM, comm_);
  if (rank_ == 0) {
    const int n = setup_.elements + 1;
    const double *xz = x_all.data(), *sz = s_all.data();
    Profile p;
    p.x.resize(n);
    p.u.resize(n);
    p.r_x.resize(n);
    p.r_y.resize(n);
    p.r_z.resize(n);
    p.position.resize(n);
    p.ground.resize(n);
    for (int i = 0; i < n; ++i) {
      p.x[i] = i * h_;
      p.position[i] = {node_position_[i][0], node_position_[i][1], node_position_[i][2]};
      const std::array<double, 3> g = setup_.ground.at(p.x[i], gf_);  // local frame
      const Eigen::Vector3d g_xyz = node_frame_[i].transpose() * Eigen::Vector3d(g[0], g[1], g[2]);
      p.ground[i] = {g_xyz[0], g_xyz[1], g_xyz[2]};
      std::memcpy(&p.u[i], xz + kDofsPerNode * i, sizeof(NodeDofs));
      p.r_x[i] = sz[kDofsPerNode * i + 0];
      p.r_y[i] = sz[kDofsPerNode * i + 1];
      p.r_z[i] = sz[kDofsPerNode * i + 2];
    }
    const double* ez = e_all.data();
    std::vector<double> N_sum(n, 0.0), eps_sum(n, 0.0), ky_sum(n, 0.0), kz_sum(n, 0.0);
    std::vector<double> vm_max(n, 0.0);
    std::vector<int> count(n, 0);
    for (int e = 0; e < setup_.elements; ++e) {
      ElementResult r;
      std::memcpy(static_cast<void*>(&r), ez + kElementResults * e, sizeof(ElementResult));
      p.x_element.push_back((e + 0.5) * h_);
      p.N_element.push_back(r.N_mid);
      p.eps_element.push_back(r.eps_mid);
      if (setup_.geometry == PipelineSetup::Geometry::corotational)
        p.local_rotation.push_back(r.local_rotation);
      for (int a = 0; a < 2; ++a) {
        const ElementEndResult& end = r.end[a];
        N_sum[e + a] += end.N;
        eps_sum[e + a] += end.eps_axial;
        ky_sum[e + a] += end.kappa_v;
        kz_sum[e + a] += end.kappa_w;
        vm_max[e + a] = std::max(vm_max[e + a], end.sigma_vm);
        ++count[e + a];
      }
    }
    const double c_out = 0.5 * setup_.pipe.D;
    for (int i = 0; i < n; ++i) {
      p.N.push_back(N_sum[i] / count[i]);
      p.kappa_y.push_back(ky_sum[i] / count[i]);
      p.kappa_z.push_back(kz_sum[i] / count[i]);
      const double eps_a = eps_sum[i] / count[i];
      const double kappa = std::hypot(p.kappa_y.back(), p.kappa_z.back());
      p.eps_max.push_back(eps_a + c_out * kappa);
      p.eps_min.push_back(eps_a - c_out * kappa);
      p.eps_bending.push_back(c_out * kappa);
      // Von Mises stress of the fibres (elastic: at the outer surface) with the hoop stress,
      // the larger of the two element ends at the node.
      p.sigma_vm.push_back(vm_max[i]);
    }
    std::copy_n(reaction.begin(), 6, p.reaction_start.begin());
    std::copy_n(reaction.begin() + 6, 6, p.reaction_end.begin());
    // Chord rotations: the angle between each element's deformed and initial chord.
    p.chord_rotation.resize(setup_.elements);
    for (int e = 0; e < setup_.elements; ++e) {
      const Eigen::Vector3d c0 = node_position_[e + 1] - node_position_[e];
      const Eigen::Vector3d c1 =
          c0 + Eigen::Vector3d(p.u[e + 1].ux - p.u[e].ux, p.u[e + 1].uy - p.u[e].uy,
                               p.u[e + 1].uz - p.u[e].uz);
      p.chord_rotation[e] = std::atan2(c0.cross(c1).norm(), c0.dot(c1));
    }
    extremes.sigma_vm_max = *std::max_element(p.sigma_vm.begin(), p.sigma_vm.end());
    extremes.eps_bending_max = *std::max_element(p.eps_bending.begin(), p.eps_bending.end());
    extremes.N_max = *std::max_element(p.N.begin(), p.N.end());
    extremes.N_min = *std::min_element(p.N.begin(), p.N.end());
    extremes.eps_max = *std::max_element(p.eps_max.begin(), p.eps_max.end());
    extremes.eps_min = *std::min_element(p.eps_min.begin(), p.eps_min.end());
    extremes.ux_start = p.u.front().ux;
    extremes.ux_end = p.u.back().ux;
    profile_ = std::move(p);
  }
  interface_results(profile_);  // collective; fills profile_ on rank 0
  MPI_Bcast(&extremes, kStepExtremes, MPI_DOUBLE, 0, comm_);
  std::copy_n(reaction.begin(), 3, rec.reaction_start.begin());
  std::copy_n(reaction.begin() + 6, 3, rec.reaction_end.begin());
  rec.N_max = extremes.N_max;
  rec.N_min = extremes.N_min;
  rec.eps_max = extremes.eps_max;
  rec.eps_min = extremes.eps_min;
  rec.ux_start = extremes.ux_start;
  rec.ux_end = extremes.ux_end;
  rec.sigma_vm_max = extremes.sigma_vm_max;
  rec.eps_bending_max = extremes.eps_bending_max;
  history_.push_back(rec);
  if (observer_) observer_(rec, profile_);
}

void PipelineAnalysis::interface_results(Profile& p) {
  if (has_interface_ < 0) {
    int local = 0;
    for (const auto& a : axial_)
      if (dynamic_cast<const PipeSectionSpring*>(a.get())) local = 1;
    MPI_Allreduce(&local, &has_interface_, 1, MPI_INT, MPI_MAX, comm_);
  }
  if (!has_interface_) return;
  if (!I_)
    petsc_check(VecCreateMPI(comm_, kInterfaceResults * xm_, PETSC_DETERMINE, &I_), "VecCreate");
  PetscScalar* ia;
  petsc_check(VecGetArray(I_, &ia), "VecGetArray");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (PetscInt k = 0; k < xm_; ++k) {
    double* out = ia + kInterfaceResults * k;
    const auto* spring = dynamic_cast<const PipeSectionSpring*>(axial_[k].get());
    if (!spring) {
      std::fill(out, out + kInterfaceResults, nan);
      continue;
    }
    // Committed states: output follows commit_springs().
    const interface::PipeSection& section = spring->section();
    out[0] = section.mean_shear_stress();
    out[1] = section.mean_contact_pressure();
    const interface::ModelInfo& info = section.point(0).model().info();
    const int names[2] = {info.index_of("void_ratio"), info.index_of("plastic_slip")};
    for (int q = 0; q < 2; ++q) {
      double sum = 0.0;
      for (int i = 0; i < interface::PipeSection::kPoints && names[q] >= 0; ++i)
        sum += section.point(i).committed().internal[names[q]];
      out[2 + q] = names[q] >= 0 ? sum / interface::PipeSection::kPoints : nan;
    }
    out[4] = section.settlement();
  }
  petsc_check(VecRestoreArray(I_, &ia), "VecRestoreArray");
  const std::vector<double> i_all = gather_interface_(I_);
  if (rank_ == 0) {
    const double* iz = i_all.data();
    const int n = setup_.elements + 1;
    std::vector<double>* fields[kInterfaceResults] = {
        &p.interface_shear_stress, &p.interface_contact_pressure, &p.interface_void_ratio,
        &p.interface_plastic_slip, &p.interface_settlement};
    for (int q = 0; q < kInterfaceResults; ++q) {
      fields[q]->resize(n);
      for (int i = 0; i < n; ++i) (*fields[q])[i] = iz[kInterfaceResults * i + q];
    }
  }
}

}  // namespace aspi::pipeline
