// Copies a distributed PETSc vector to rank 0, for outputs and checkpoints.
#pragma once

#include <petscvec.h>

#include <vector>

namespace aspi::pipeline {

/// Collective: the entries of `v` in global order on rank 0 (empty on the other ranks).
std::vector<double> gather_to_zero(Vec v);

}  // namespace aspi::pipeline
