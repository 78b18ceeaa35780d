// Copies a distributed PETSc vector to rank 0, for outputs and checkpoints.
#include "pipeline/gather_to_zero.hpp"

#include <stdexcept>

#include "pipeline/petsc_compat.hpp"

namespace aspi::pipeline {

std::vector<double> gather_owned_to_zero(const std::vector<double>& mine, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const int n = static_cast<int>(mine.size());
  std::vector<int> counts(static_cast<std::size_t>(size)),
      offsets(static_cast<std::size_t>(size), 0);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  std::vector<double> all;
  if (rank == 0) {
    for (int r = 1; r < size; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
    all.resize(static_cast<std::size_t>(offsets[size - 1] + counts[size - 1]));
  }
  MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0,
              comm);
  return all;
}

GatherToZero::~GatherToZero() {
  // Destruction must not throw: PETSc errors here are ignored.
  if (target_) VecDestroy(&target_);
  if (scatter_) VecScatterDestroy(&scatter_);
}

std::vector<double> GatherToZero::operator()(Vec v) {
  PetscInt size = 0, local_size = 0;
  petsc_check(VecGetSize(v, &size), "VecGetSize");
  petsc_check(VecGetLocalSize(v, &local_size), "VecGetLocalSize");
  if (!scatter_) {
    petsc_check(VecScatterCreateToZero(v, &scatter_, &target_), "VecScatterCreateToZero");
    size_ = size;
    local_size_ = local_size;
  } else if (size != size_ || local_size != local_size_) {
    throw std::logic_error(
        "GatherToZero: a vector of another layout than the one it was built for");
  }
  petsc_check(VecScatterBegin(scatter_, v, target_, INSERT_VALUES, SCATTER_FORWARD), "scatter");
  petsc_check(VecScatterEnd(scatter_, v, target_, INSERT_VALUES, SCATTER_FORWARD), "scatter");
  PetscInt n = 0;  // the global size on rank 0, 0 elsewhere
  petsc_check(VecGetLocalSize(target_, &n), "VecGetLocalSize");
  const PetscScalar* a;
  petsc_check(VecGetArrayRead(target_, &a), "VecGetArrayRead");
  std::vector<double> out(a, a + n);
  petsc_check(VecRestoreArrayRead(target_, &a), "VecRestoreArrayRead");
  return out;
}

}  // namespace aspi::pipeline
