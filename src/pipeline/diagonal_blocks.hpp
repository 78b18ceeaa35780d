// In-place assembly of the node-diagonal blocks of the block Jacobian (soil springs, held dofs).
#pragma once

#include <petscmat.h>

#include <vector>

namespace aspi::pipeline {

/// The block rows of a block (MPI)BAIJ matrix whose pattern is final, found once in the owned
/// part's storage, so that per-node contributions (the soil springs and held dofs) are added in
/// place instead of through one MatSetValuesBlocked call (a row search) per node. Each row can
/// start from the values of a matrix of the same pattern (the elastic pipe's constant element
/// stiffness), copied row by row as the nodes are added: one pass over memory instead of a
/// MatCopy and a second pass. The sums are those of MatCopy and MatSetValuesBlocked with
/// ADD_VALUES, bit for bit. Locate after the first full assembly: the pattern of a preallocated
/// matrix is compressed there.
class DiagonalBlocks {
 public:
  bool located() const { return !diagonal_.empty(); }
  /// Finds the rows and the diagonal block of every owned block row of P (assembled).
  PetscErrorCode locate(Mat P, PetscInt block_size);
  /// Starts adding to P. With `base` (same pattern as P, e.g. its MatDuplicate), each row added
  /// is first set to base's row, and the columns of other ranks' nodes are copied at once.
  PetscErrorCode begin(Mat P, Mat base);
  /// Adds a row-major block (block_size x block_size) to owned block row k's diagonal block;
  /// between begin and end, with a base: once for every owned row.
  void add(PetscInt k, const PetscScalar* block) {
    if (base_values_) {
      const PetscInt n = row_[k + 1] - row_[k];
      for (PetscInt j = 0; j < n; ++j) values_[row_[k] + j] = base_values_[row_[k] + j];
    }
    PetscScalar* a = values_ + diagonal_[k];  // PETSc stores each block column by column
    for (PetscInt r = 0; r < bs_; ++r)
      for (PetscInt c = 0; c < bs_; ++c) a[c * bs_ + r] += block[r * bs_ + c];
  }
  /// Ends adding. Assemble P afterwards (MatAssemblyBegin/End), which moves its state on, so
  /// that a factorisation sees the new values.
  PetscErrorCode end();

 private:
  std::vector<PetscInt> row_;       // per owned block row and one past: start of its values
  std::vector<PetscInt> diagonal_;  // per owned block row: start of its diagonal block's values
  PetscInt bs_ = 0;
  // Between begin and end: the owned parts of P and of the base (nullptr: none) and their values.
  Mat owned_ = nullptr, base_owned_ = nullptr;
  PetscScalar* values_ = nullptr;
  PetscScalar* base_values_ = nullptr;
};

}  // namespace aspi::pipeline
