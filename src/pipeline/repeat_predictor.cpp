// Predictor for a load step that repeats an earlier one (the cycles of a thermal or PGD history).
#include "pipeline/repeat_predictor.hpp"

#include <stdexcept>
#include <utility>

#include "pipeline/petsc_compat.hpp"

namespace aspi::pipeline {

std::size_t RepeatPredictor::index_of(const StepLoads& loads) const {
  std::size_t k = 0;
  while (k < steps_.size() && !(steps_[k].loads == loads)) ++k;
  return k;
}

bool RepeatPredictor::predict(const StepLoads& loads, Vec x) const {
  const std::size_t k = index_of(loads);
  if (k == steps_.size()) return false;
  const Step* s = &steps_[k];
  PetscInt n = 0;
  petsc_check(VecGetLocalSize(x, &n), "VecGetLocalSize");
  if (static_cast<std::size_t>(n) != s->dx.size())
    throw std::logic_error("RepeatPredictor: an increment of another layout");
  PetscScalar* a;
  petsc_check(VecGetArray(x, &a), "VecGetArray");
  for (PetscInt i = 0; i < n; ++i) a[i] += s->dx[i];
  petsc_check(VecRestoreArray(x, &a), "VecRestoreArray");
  return true;
}

void RepeatPredictor::store(const StepLoads& loads, Vec x, Vec x_start) {
  const std::size_t k = index_of(loads);
  if (k == steps_.size()) {
    if (steps_.size() >= capacity_) return;
    steps_.push_back({loads, {}});
  }
  Step* s = &steps_[k];
  PetscInt n = 0;
  petsc_check(VecGetLocalSize(x, &n), "VecGetLocalSize");
  const PetscScalar *a, *a0;
  petsc_check(VecGetArrayRead(x, &a), "VecGetArrayRead");
  petsc_check(VecGetArrayRead(x_start, &a0), "VecGetArrayRead");
  s->dx.resize(static_cast<std::size_t>(n));
  for (PetscInt i = 0; i < n; ++i) s->dx[i] = a[i] - a0[i];
  petsc_check(VecRestoreArrayRead(x_start, &a0), "VecRestoreArrayRead");
  petsc_check(VecRestoreArrayRead(x, &a), "VecRestoreArrayRead");
}

void RepeatPredictor::restore(const StepLoads& loads, std::vector<double> dx_owned) {
  steps_.push_back({loads, std::move(dx_owned)});
}

}  // namespace aspi::pipeline
