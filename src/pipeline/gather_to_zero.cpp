// Copies a distributed PETSc vector to rank 0, for outputs and checkpoints.
#include "pipeline/gather_to_zero.hpp"

#include "pipeline/petsc_compat.hpp"

namespace aspi::pipeline {

std::vector<double> gather_to_zero(Vec v) {
  VecScatter to_zero;
  Vec vz;
  petsc_check(VecScatterCreateToZero(v, &to_zero, &vz), "VecScatterCreateToZero");
  petsc_check(VecScatterBegin(to_zero, v, vz, INSERT_VALUES, SCATTER_FORWARD), "scatter");
  petsc_check(VecScatterEnd(to_zero, v, vz, INSERT_VALUES, SCATTER_FORWARD), "scatter");
  PetscInt n = 0;  // the global size on rank 0, 0 elsewhere
  petsc_check(VecGetLocalSize(vz, &n), "VecGetLocalSize");
  const PetscScalar* a;
  petsc_check(VecGetArrayRead(vz, &a), "VecGetArrayRead");
  std::vector<double> out(a, a + n);
  petsc_check(VecRestoreArrayRead(vz, &a), "VecRestoreArrayRead");
  petsc_check(VecDestroy(&vz), "VecDestroy");
  petsc_check(VecScatterDestroy(&to_zero), "VecScatterDestroy");
  return out;
}

}  // namespace aspi::pipeline
