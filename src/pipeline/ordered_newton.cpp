// Rank-count-independent Newton decisions: ordered norms, backtracking line search, convergence.
#include "pipeline/ordered_newton.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace aspi::pipeline {

PetscErrorCode ordered_norm(Vec v, PetscInt block, PetscReal* norm) {
  PetscFunctionBeginUser;
  MPI_Comm comm;
  PetscCall(PetscObjectGetComm(reinterpret_cast<PetscObject>(v), &comm));
  PetscInt n;
  PetscCall(VecGetLocalSize(v, &n));
  const int nodes = static_cast<int>(n / block);
  std::vector<double> local(static_cast<std::size_t>(nodes), 0.0);
  const PetscScalar* a;
  PetscCall(VecGetArrayRead(v, &a));
  for (int i = 0; i < nodes; ++i)
    for (PetscInt c = 0; c < block; ++c) local[i] += a[i * block + c] * a[i * block + c];
  PetscCall(VecRestoreArrayRead(v, &a));
  int size = 1;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  double sum = 0.0;
  if (size == 1) {
    for (double s : local) sum += s;
  } else {
    std::vector<int> counts(static_cast<std::size_t>(size)), offsets(counts.size(), 0);
    PetscCallMPI(MPI_Allgather(&nodes, 1, MPI_INT, counts.data(), 1, MPI_INT, comm));
    for (std::size_t r = 1; r < counts.size(); ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
    std::vector<double> all(static_cast<std::size_t>(offsets.back() + counts.back()));
    PetscCallMPI(MPI_Allgatherv(local.data(), nodes, MPI_DOUBLE, all.data(), counts.data(),
                                offsets.data(), MPI_DOUBLE, comm));
    for (double s : all) sum += s;  // the ranks own consecutive nodes in order
  }
  *norm = std::sqrt(sum);
  PetscFunctionReturn(0);
}

namespace {

/// Largest |y| over the first `translations` dofs of every node (same on every rank: a maximum
/// does not depend on the order of its reduction).
PetscErrorCode largest_translation(Vec y, PetscInt block, PetscInt translations, PetscReal* m) {
  PetscFunctionBeginUser;
  PetscInt n;
  PetscCall(VecGetLocalSize(y, &n));
  const PetscScalar* a;
  PetscCall(VecGetArrayRead(y, &a));
  PetscReal local = 0.0;
  for (PetscInt i = 0; i < n; i += block)
    for (PetscInt c = 0; c < translations; ++c) local = std::max(local, std::abs(a[i + c]));
  PetscCall(VecRestoreArrayRead(y, &a));
  MPI_Comm comm;
  PetscCall(PetscObjectGetComm(reinterpret_cast<PetscObject>(y), &comm));
  PetscCallMPI(MPI_Allreduce(&local, m, 1, MPIU_REAL, MPI_MAX, comm));
  PetscFunctionReturn(0);
}

/// Backtracking on |F(x - lambda y)| from lambda = 1 (Dennis and Schnabel's quadratic, then
/// cubic, interpolation, as PETSc's bt), SNESLINESEARCHSHELL's user function.
PetscErrorCode ordered_backtracking(SNESLineSearch ls, void* ctx) {
  PetscFunctionBeginUser;
  const OrderedNewton& newton = *static_cast<OrderedNewton*>(ctx);
  const PetscInt block = newton.block;
  constexpr PetscReal kAlpha = 1e-4;  // Armijo: sufficient decrease of |F|^2 / 2
  constexpr int kMaxCuts = 40;        // lambda down to about 1e-12 at least
  constexpr PetscReal kMinLambda = 1e-12;
  SNES snes;
  PetscCall(SNESLineSearchGetSNES(ls, &snes));
  Vec X, F, Y, W, G;
  PetscCall(SNESLineSearchGetVecs(ls, &X, &F, &Y, &W, &G));
  PetscReal f0;
  PetscCall(ordered_norm(F, block, &f0));
  // phi(lambda) = |F(x - lambda y)|^2 / 2, phi(0) = f0^2 / 2, phi'(0) = -f0^2 (Newton step).
  const PetscReal phi0 = 0.5 * f0 * f0, slope = -f0 * f0;
  PetscReal lambda = 1.0, g = std::numeric_limits<PetscReal>::infinity();
  // A Newton step that would move a node further than max_translation starts shortened (where
  // the soil's tangent softens to zero the linearised pipe is nearly free, and its step
  // unbounded): the direction is kept, so the step is a damped Newton step.
  if (newton.translations > 0 && std::isfinite(newton.max_translation)) {
    PetscReal longest = 0.0;
    PetscCall(largest_translation(Y, block, newton.translations, &longest));
    if (longest > newton.max_translation) lambda = newton.max_translation / longest;
  }
  PetscReal lambda_prev = 0.0, phi_prev = 0.0;  // the last finite trial, for the cubic
  bool accepted = false;
  for (int cut = 0; cut <= kMaxCuts && lambda >= kMinLambda; ++cut) {
    PetscCall(VecWAXPY(W, -lambda, Y, X));
    PetscCall(SNESComputeFunction(snes, W, G));  // a refused trial comes back as Inf
    PetscCall(ordered_norm(G, block, &g));
    const PetscReal phi = 0.5 * g * g;
    if (std::isfinite(g) && phi <= phi0 + kAlpha * lambda * slope) {
      accepted = true;
      break;
    }
    PetscReal next = 0.5 * lambda;  // a refused or non-finite trial: halve
    if (std::isfinite(g)) {
      if (lambda_prev == 0.0) {  // the quadratic through phi(0), phi'(0) and phi(lambda)
        next = -slope * lambda * lambda / (2.0 * (phi - phi0 - slope * lambda));
      } else {  // the cubic through phi(0), phi'(0), phi(lambda) and phi(lambda_prev)
        const PetscReal t1 = (phi - phi0 - slope * lambda) / (lambda * lambda);
        const PetscReal t2 = (phi_prev - phi0 - slope * lambda_prev) / (lambda_prev * lambda_prev);
        const PetscReal a = (t1 - t2) / (lambda - lambda_prev);
        const PetscReal b = (lambda * t2 - lambda_prev * t1) / (lambda - lambda_prev);
        const PetscReal disc = b * b - 3.0 * a * slope;
        if (a == 0.0)
          next = -slope / (2.0 * b);
        else if (disc >= 0.0)
          next = (-b + std::sqrt(disc)) / (3.0 * a);
      }
      if (!std::isfinite(next)) next = 0.5 * lambda;
      next = std::clamp(next, 0.1 * lambda, 0.5 * lambda);
      lambda_prev = lambda;
      phi_prev = phi;
    }
    lambda = next;
  }
  if (!accepted) {
    PetscCall(SNESLineSearchSetReason(ls, SNES_LINESEARCH_FAILED_REDUCT));
    PetscFunctionReturn(0);
  }
  PetscCall(VecCopy(W, X));
  PetscCall(VecCopy(G, F));
  PetscCall(VecScale(Y, lambda));  // the update taken, as PETSc's line searches leave it
  PetscReal xnorm, ynorm;
  PetscCall(ordered_norm(X, block, &xnorm));
  PetscCall(ordered_norm(Y, block, &ynorm));
  PetscCall(SNESLineSearchSetNorms(ls, xnorm, g, ynorm));
  PetscCall(SNESLineSearchSetLambda(ls, lambda));
  PetscCall(SNESLineSearchSetReason(ls, SNES_LINESEARCH_SUCCEEDED));
  PetscFunctionReturn(0);
}

/// SNESConvergedDefault on ordered norms: the initial residual norm is recomputed (NEWTONLS
/// takes it from VecNorm); later ones come from ordered_backtracking.
PetscErrorCode ordered_converged(SNES snes, PetscInt it, PetscReal xnorm, PetscReal snorm,
                                 PetscReal fnorm, SNESConvergedReason* reason, void* ctx) {
  PetscFunctionBeginUser;
  if (it == 0) {
    Vec F;
    PetscCall(SNESGetFunction(snes, &F, nullptr, nullptr));
    PetscCall(ordered_norm(F, static_cast<OrderedNewton*>(ctx)->block, &fnorm));
  }
  PetscCall(SNESConvergedDefault(snes, it, xnorm, snorm, fnorm, reason, nullptr));
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode use_ordered_newton(SNES snes, OrderedNewton* context) {
  PetscFunctionBeginUser;
  SNESLineSearch ls;
  PetscCall(SNESGetLineSearch(snes, &ls));
  PetscCall(SNESLineSearchSetType(ls, SNESLINESEARCHSHELL));
  PetscCall(SNESLineSearchShellSetUserFunc(ls, ordered_backtracking, context));
  PetscCall(SNESSetConvergenceTest(snes, ordered_converged, context, nullptr));
  PetscFunctionReturn(0);
}

}  // namespace aspi::pipeline
