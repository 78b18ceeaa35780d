// Unit tests of the rank-count-independent Newton pieces: the ordered norm against PETSc's, and
// the line search on a small nonlinear system (a Newton step cut back, then convergence).
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/ordered_newton.hpp"

namespace {

using namespace aspi::pipeline;

TEST(OrderedNewton, OrderedNormIsTheEuclideanNorm) {
  Vec v;
  ASSERT_EQ(VecCreateMPI(PETSC_COMM_WORLD, 6 * 5, PETSC_DETERMINE, &v), 0);
  PetscInt lo, hi;
  VecGetOwnershipRange(v, &lo, &hi);
  for (PetscInt i = lo; i < hi; ++i) VecSetValue(v, i, std::sin(0.7 * i) * (1 + i), INSERT_VALUES);
  VecAssemblyBegin(v);
  VecAssemblyEnd(v);
  PetscReal ordered = 0.0, petsc = 0.0;
  ASSERT_EQ(ordered_norm(v, 6, &ordered), 0);
  VecNorm(v, NORM_2, &petsc);
  EXPECT_NEAR(ordered, petsc, 1e-14 * petsc);
  EXPECT_GT(ordered, 0.0);
  VecSet(v, PETSC_INFINITY);
  ordered_norm(v, 6, &ordered);
  EXPECT_TRUE(std::isinf(ordered));
  VecDestroy(&v);
}

// F(x) = atan(x) - 1 per entry from x = 10, where full Newton steps run away (the first lands
// at -37.6, the next beyond -2000): the line search cuts the first steps back, and the default
// tests then declare convergence at x = tan(1).
PetscErrorCode atan_residual(SNES, Vec x, Vec f, void*) {
  const PetscScalar* xa;
  PetscScalar* fa;
  PetscInt n;
  VecGetLocalSize(x, &n);
  VecGetArrayRead(x, &xa);
  VecGetArray(f, &fa);
  for (PetscInt i = 0; i < n; ++i) fa[i] = std::atan(xa[i]) - 1.0;
  VecRestoreArrayRead(x, &xa);
  VecRestoreArray(f, &fa);
  return 0;
}

PetscErrorCode atan_jacobian(SNES, Vec x, Mat A, Mat, void*) {
  const PetscScalar* xa;
  PetscInt lo, hi;
  VecGetOwnershipRange(x, &lo, &hi);
  VecGetArrayRead(x, &xa);
  for (PetscInt i = lo; i < hi; ++i)
    MatSetValue(A, i, i, 1.0 / (1.0 + xa[i - lo] * xa[i - lo]), INSERT_VALUES);
  VecRestoreArrayRead(x, &xa);
  MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY);
  MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY);
  return 0;
}

TEST(OrderedNewton, LineSearchTamesADivergingNewtonIteration) {
  const PetscInt n = 6 * 3;
  Vec x, r;
  Mat J;
  SNES snes;
  VecCreateMPI(PETSC_COMM_WORLD, n, PETSC_DETERMINE, &x);
  VecDuplicate(x, &r);
  MatCreateAIJ(PETSC_COMM_WORLD, n, n, PETSC_DETERMINE, PETSC_DETERMINE, 1, nullptr, 0, nullptr,
               &J);
  SNESCreate(PETSC_COMM_WORLD, &snes);
  SNESSetType(snes, SNESNEWTONLS);
  SNESSetFunction(snes, r, atan_residual, nullptr);
  SNESSetJacobian(snes, J, J, atan_jacobian, nullptr);
  OrderedNewton context;
  context.block = 6;
  ASSERT_EQ(use_ordered_newton(snes, &context), 0);
  KSP ksp;
  PC pc;
  SNESGetKSP(snes, &ksp);
  KSPSetType(ksp, KSPPREONLY);
  KSPGetPC(ksp, &pc);
  PCSetType(pc, PCJACOBI);  // exact for a diagonal Jacobian
  SNESSetTolerances(snes, 1e-12, 1e-12, 0.0, 50, 1000);
  VecSet(x, 10.0);
  SNESSolve(snes, nullptr, x);
  SNESConvergedReason reason;
  SNESGetConvergedReason(snes, &reason);
  EXPECT_GT(reason, 0);
  PetscReal lo, hi;
  VecMin(x, nullptr, &lo);
  VecMax(x, nullptr, &hi);
  EXPECT_NEAR(lo, std::tan(1.0), 1e-10);
  EXPECT_NEAR(hi, std::tan(1.0), 1e-10);
  PetscInt iterations;
  SNESGetIterationNumber(snes, &iterations);
  EXPECT_LT(iterations, 15);
  SNESDestroy(&snes);
  MatDestroy(&J);
  VecDestroy(&r);
  VecDestroy(&x);
}

}  // namespace
