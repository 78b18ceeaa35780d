// In-place assembly of the node-diagonal blocks of the block Jacobian (soil springs, held dofs).
#include "pipeline/diagonal_blocks.hpp"

#include <algorithm>

namespace aspi::pipeline {

namespace {

/// The owned rows' columns of P (all of P on one rank) and, on several ranks, the part with
/// the other ranks' columns (nullptr on one rank).
PetscErrorCode parts(Mat P, Mat* owned, Mat* others) {
  PetscFunctionBeginUser;
  MatType type;
  PetscCall(MatGetType(P, &type));
  PetscBool mpi = PETSC_FALSE;
  PetscCall(PetscStrcmp(type, MATMPIBAIJ, &mpi));
  if (mpi) {
    PetscCall(MatMPIBAIJGetSeqBAIJ(P, owned, others, nullptr));
  } else {
    *owned = P;
    *others = nullptr;
  }
  PetscFunctionReturn(0);
}

/// Number of stored values of a SeqBAIJ part.
PetscErrorCode stored_values(Mat A, PetscInt block_size, PetscInt* n) {
  PetscFunctionBeginUser;
  PetscInt rows = 0;
  const PetscInt *ia = nullptr, *ja = nullptr;
  PetscBool done = PETSC_FALSE;
  PetscCall(MatGetRowIJ(A, 0, PETSC_FALSE, PETSC_TRUE, &rows, &ia, &ja, &done));
  if (!done) SETERRQ(PETSC_COMM_SELF, PETSC_ERR_SUP, "no row structure for the node blocks");
  *n = ia[rows] * block_size * block_size;
  PetscCall(MatRestoreRowIJ(A, 0, PETSC_FALSE, PETSC_TRUE, &rows, &ia, &ja, &done));
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode DiagonalBlocks::locate(Mat P, PetscInt block_size) {
  PetscFunctionBeginUser;
  Mat A, B;
  PetscCall(parts(P, &A, &B));
  PetscInt rows = 0;
  const PetscInt *ia = nullptr, *ja = nullptr;
  PetscBool done = PETSC_FALSE;
  // Block-compressed row structure of the owned part: its column indices are local block rows.
  PetscCall(MatGetRowIJ(A, 0, PETSC_FALSE, PETSC_TRUE, &rows, &ia, &ja, &done));
  if (!done) SETERRQ(PETSC_COMM_SELF, PETSC_ERR_SUP, "no row structure for the node blocks");
  const PetscInt values_per_block = block_size * block_size;
  std::vector<PetscInt> row(static_cast<size_t>(rows) + 1), diagonal(static_cast<size_t>(rows), -1);
  for (PetscInt k = 0; k <= rows; ++k) row[k] = ia[k] * values_per_block;
  for (PetscInt k = 0; k < rows; ++k)
    for (PetscInt p = ia[k]; p < ia[k + 1]; ++p)
      if (ja[p] == k) diagonal[k] = p * values_per_block;
  PetscCall(MatRestoreRowIJ(A, 0, PETSC_FALSE, PETSC_TRUE, &rows, &ia, &ja, &done));
  if (std::find(diagonal.begin(), diagonal.end(), -1) != diagonal.end())
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_PLIB, "a block row without its diagonal block");
  row_ = std::move(row);
  diagonal_ = std::move(diagonal);
  bs_ = block_size;
  PetscFunctionReturn(0);
}

PetscErrorCode DiagonalBlocks::begin(Mat P, Mat base) {
  PetscFunctionBeginUser;
  Mat B;
  PetscCall(parts(P, &owned_, &B));
  PetscCall(MatSeqBAIJGetArray(owned_, &values_));
  if (base) {
    Mat B0;
    PetscCall(parts(base, &base_owned_, &B0));
    PetscCall(MatSeqBAIJGetArray(base_owned_, &base_values_));
    if (B) {  // the couplings with other ranks' nodes: no node block goes there
      PetscInt n = 0, n0 = 0;
      PetscCall(stored_values(B, bs_, &n));
      PetscCall(stored_values(B0, bs_, &n0));
      if (n != n0) SETERRQ(PETSC_COMM_SELF, PETSC_ERR_ARG_INCOMP, "base of another pattern");
      PetscScalar *b, *b0;
      PetscCall(MatSeqBAIJGetArray(B, &b));
      PetscCall(MatSeqBAIJGetArray(B0, &b0));
      std::copy_n(b0, n, b);
      PetscCall(MatSeqBAIJRestoreArray(B0, &b0));
      PetscCall(MatSeqBAIJRestoreArray(B, &b));
    }
  }
  PetscFunctionReturn(0);
}

PetscErrorCode DiagonalBlocks::end() {
  PetscFunctionBeginUser;
  PetscCall(MatSeqBAIJRestoreArray(owned_, &values_));
  if (base_owned_) PetscCall(MatSeqBAIJRestoreArray(base_owned_, &base_values_));
  owned_ = base_owned_ = nullptr;
  values_ = base_values_ = nullptr;
  PetscFunctionReturn(0);
}

}  // namespace aspi::pipeline
