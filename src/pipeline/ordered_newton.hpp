// Newton decisions that do not depend on the number of ranks: norms summed node by node in
// chainage order, and the backtracking line search and convergence test that use them.
#pragma once

#include <limits>

#include "pipeline/petsc_compat.hpp"

namespace aspi::pipeline {

/// Euclidean norm of a vector of a 1D DMDA with `block` dofs per node, summed node by node in
/// global node order whatever the partition: each node's squares in dof order, then the nodes'
/// sums in order on every rank (gathered). A reduction of rank partial sums would round
/// differently on every rank count, and the line search and convergence test would then take
/// different decisions on borderline steps. Cost: one gather of a double per node.
PetscErrorCode ordered_norm(Vec v, PetscInt block, PetscReal* norm);

/// What the line search and the convergence test need.
struct OrderedNewton {
  PetscInt block = 1;  ///< dofs per node; the first `translations` of each are displacements (m)
  PetscInt translations = 0;
  /// Longest displacement of any node in one Newton update (m); a longer Newton step is
  /// shortened to it before the line search tries it (infinity: no limit).
  PetscReal max_translation = std::numeric_limits<PetscReal>::infinity();
};

/// Installs on `snes` (SNESNEWTONLS) a backtracking line search (Armijo on the residual norm
/// with the Newton slope -|F|^2, quadratic then cubic interpolation clamped to [0.1, 0.5] of
/// the last step, up to 40 cuts, a trial refused by the residual halves the step; the first trial
/// is the Newton step, or the part of it that moves no node by more than max_translation) and the
/// default
/// convergence test fed with ordered norms, so that one rank and several take the same steps.
/// `context` must outlive the solver. Options given later (-snes_linesearch_type bt) replace
/// the line search.
PetscErrorCode use_ordered_newton(SNES snes, OrderedNewton* context);

}  // namespace aspi::pipeline
