// Unit tests of the in-place node-block assembly: the same matrix, bit for bit, as MatCopy and
// MatSetValuesBlocked with ADD_VALUES, on one rank and on several.
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/diagonal_blocks.hpp"

namespace {

using aspi::pipeline::DiagonalBlocks;

constexpr PetscInt kBs = 6;
constexpr PetscInt kNodesPerRank = 4;

/// A block-tridiagonal chain of nodes (the pipe's pattern) with unsymmetric values.
Mat chain() {
  Mat M;
  MatCreateBAIJ(PETSC_COMM_WORLD, kBs, kBs * kNodesPerRank, kBs * kNodesPerRank, PETSC_DETERMINE,
                PETSC_DETERMINE, 3, nullptr, 1, nullptr, &M);
  PetscInt lo, hi, n;
  MatGetOwnershipRange(M, &lo, &hi);
  MatGetSize(M, &n, nullptr);
  for (PetscInt i = lo / kBs; i < hi / kBs; ++i)
    for (PetscInt j = i - 1; j <= i + 1; ++j) {
      if (j < 0 || j >= n / kBs) continue;
      PetscScalar v[kBs * kBs];
      for (int q = 0; q < kBs * kBs; ++q) v[q] = std::sin(0.37 * q + 1.3 * i + 0.71 * j) / 3.0;
      MatSetValuesBlocked(M, 1, &i, 1, &j, v, INSERT_VALUES);
    }
  MatAssemblyBegin(M, MAT_FINAL_ASSEMBLY);
  MatAssemblyEnd(M, MAT_FINAL_ASSEMBLY);
  return M;
}

/// Node k's block: unsymmetric, so that an orientation mistake shows.
void node_block(PetscInt i, PetscScalar* b) {
  for (int q = 0; q < kBs * kBs; ++q) b[q] = std::cos(0.23 * q * q + 0.9 * i) / 7.0;
}

/// The largest |difference| of two matrices (0 when equal bit for bit).
double largest_difference(Mat A, Mat B) {
  Mat D;
  MatDuplicate(A, MAT_COPY_VALUES, &D);
  MatAXPY(D, -1.0, B, SAME_NONZERO_PATTERN);
  PetscReal norm = 0.0;
  MatNorm(D, NORM_INFINITY, &norm);
  MatDestroy(&D);
  return norm;
}

TEST(DiagonalBlocks, AddsNodeBlocksAsMatSetValuesBlockedDoes) {
  for (const bool with_base : {false, true}) {
    Mat K = chain(), reference, P;
    MatDuplicate(K, MAT_COPY_VALUES, &reference);
    MatDuplicate(K, with_base ? MAT_DO_NOT_COPY_VALUES : MAT_COPY_VALUES, &P);
    PetscInt lo, hi;
    MatGetOwnershipRange(K, &lo, &hi);
    PetscScalar b[kBs * kBs];
    for (PetscInt i = lo / kBs; i < hi / kBs; ++i) {
      node_block(i, b);
      MatSetValuesBlocked(reference, 1, &i, 1, &i, b, ADD_VALUES);
    }
    MatAssemblyBegin(reference, MAT_FINAL_ASSEMBLY);
    MatAssemblyEnd(reference, MAT_FINAL_ASSEMBLY);

    DiagonalBlocks blocks;
    ASSERT_FALSE(blocks.located());
    ASSERT_EQ(blocks.locate(P, kBs), 0);
    ASSERT_TRUE(blocks.located());
    ASSERT_EQ(blocks.begin(P, with_base ? K : nullptr), 0);
    for (PetscInt i = lo / kBs; i < hi / kBs; ++i) {
      node_block(i, b);
      blocks.add(i - lo / kBs, b);
    }
    ASSERT_EQ(blocks.end(), 0);
    MatAssemblyBegin(P, MAT_FINAL_ASSEMBLY);
    MatAssemblyEnd(P, MAT_FINAL_ASSEMBLY);
    EXPECT_EQ(largest_difference(reference, P), 0.0) << (with_base ? "with" : "without") << " base";
    // and the node blocks did reach the matrix (P is not simply K)
    EXPECT_GT(largest_difference(K, P), 0.1);
    MatDestroy(&K);
    MatDestroy(&reference);
    MatDestroy(&P);
  }
}

}  // namespace
