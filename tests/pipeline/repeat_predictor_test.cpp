// Unit tests of the repeated-step predictor: what it keeps, what it adds, and its bound.
#include <gtest/gtest.h>

#include "pipeline/repeat_predictor.hpp"

namespace {

using aspi::pipeline::RepeatPredictor;
using aspi::pipeline::StepLoads;

Vec filled(double value) {
  Vec v;
  VecCreateMPI(PETSC_COMM_WORLD, 12, PETSC_DETERMINE, &v);
  VecSet(v, value);
  return v;
}

double first_entry(Vec v) {
  const PetscScalar* a;
  VecGetArrayRead(v, &a);
  const double x = a[0];
  VecRestoreArrayRead(v, &a);
  return x;
}

TEST(RepeatPredictor, AddsTheLatestIncrementOfTheSameLoadsOnly) {
  RepeatPredictor p(2);
  const StepLoads heat{{0, 0, 0}, {30, 0, 0}}, cool{{30, 0, 0}, {0, 0, 0}};
  Vec start = filled(1.0), end = filled(1.25), x = filled(2.0);
  EXPECT_FALSE(p.predict(heat, x));
  EXPECT_DOUBLE_EQ(first_entry(x), 2.0);  // untouched without a held step
  p.store(heat, end, start);              // increment 0.25
  EXPECT_TRUE(p.predict(heat, x));
  EXPECT_DOUBLE_EQ(first_entry(x), 2.25);
  EXPECT_FALSE(p.predict(cool, x));
  VecSet(end, 1.5);
  p.store(heat, end, start);  // the same loads again: updated to the latest increment, 0.5
  EXPECT_EQ(p.size(), 1u);
  EXPECT_TRUE(p.predict(heat, x));
  EXPECT_DOUBLE_EQ(first_entry(x), 2.75);
  VecDestroy(&start);
  VecDestroy(&end);
  VecDestroy(&x);
}

TEST(RepeatPredictor, HoldsAtMostItsCapacityTheFirstStepsStored) {
  RepeatPredictor p(2);
  Vec start = filled(0.0), end = filled(1.0), x = filled(0.0);
  for (int k = 0; k < 3; ++k) p.store(StepLoads{{0, 0, 0}, {10.0 * (k + 1), 0, 0}}, end, start);
  EXPECT_EQ(p.size(), 2u);
  EXPECT_TRUE(p.predict(StepLoads{{0, 0, 0}, {20, 0, 0}}, x));
  EXPECT_FALSE(p.predict(StepLoads{{0, 0, 0}, {30, 0, 0}}, x));
  EXPECT_EQ(p.increment(0).size(), p.increment(1).size());
  VecDestroy(&start);
  VecDestroy(&end);
  VecDestroy(&x);
}

}  // namespace
