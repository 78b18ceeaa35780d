// Copies a distributed PETSc vector to rank 0, for outputs and checkpoints.
#pragma once

#include <petscvec.h>

#include <vector>

namespace aspi::pipeline {

/// Collective: every rank's `mine` one after the other in rank order on rank 0 (empty on the
/// others); for entries held in plain arrays, which the 1D DMDA's ranks own in global order.
std::vector<double> gather_owned_to_zero(const std::vector<double>& mine, MPI_Comm comm);

/// Copies distributed vectors of one layout to rank 0, again and again (the results of every
/// step, checkpoints): the scatter and rank 0's target are built on the first call and kept.
class GatherToZero {
 public:
  GatherToZero() = default;
  GatherToZero(const GatherToZero&) = delete;
  GatherToZero& operator=(const GatherToZero&) = delete;
  ~GatherToZero();
  /// Collective: the entries of `v` in global order on rank 0 (empty on the other ranks); `v`
  /// must have the layout of the first vector gathered.
  std::vector<double> operator()(Vec v);

 private:
  VecScatter scatter_ = nullptr;
  Vec target_ = nullptr;
  PetscInt size_ = 0, local_size_ = 0;  // the layout it was built for
};

}  // namespace aspi::pipeline
