// Predictor for a load step that repeats an earlier one (the cycles of a thermal or PGD history).
#pragma once

#include <petscvec.h>

#include <array>
#include <cstddef>
#include <vector>

namespace aspi::pipeline {

/// The loads at the two ends of a load step, each (temperature change K, pressure Pa, ground
/// factor -): at the converged start and at the target.
struct StepLoads {
  std::array<double, 3> from{}, to{};
  bool operator==(const StepLoads& o) const { return from == o.from && to == o.to; }
};

/// The converged displacement increments of earlier load steps, by their loads. A step whose
/// loads repeat those of an earlier step (heat-up n + 1 after heat-up n) starts from the last
/// converged state plus that step's increment: after a few cycles the pipe's response repeats
/// nearly, and Newton starts close to the answer instead of at the secant extrapolation, which
/// cannot see a reversal coming. The caller stores the steps of stages that a later stage
/// repeats. Holds at most `capacity` distinct steps (the first ones stored; a step already held
/// is updated to its latest cycle), each as this rank's entries of the solution: at most
/// `capacity` times the solution's size in memory (0.96 MB each at 10 km of 0.5 m elements).
class RepeatPredictor {
 public:
  explicit RepeatPredictor(std::size_t capacity = 16) : capacity_(capacity) {}
  /// Adds the increment of the last converged step with these loads to x; false (x unchanged)
  /// when no step with these loads is held.
  bool predict(const StepLoads& loads, Vec x) const;
  /// Keeps x - x_start as the increment of a converged step with these loads.
  void store(const StepLoads& loads, Vec x, Vec x_start);
  /// Number of steps held, and the most it holds.
  std::size_t size() const { return steps_.size(); }
  std::size_t capacity() const { return capacity_; }
  /// The loads of held step k, for a checkpoint.
  const StepLoads& loads(std::size_t k) const { return steps_[k].loads; }
  /// This rank's entries of held step k's increment, for a checkpoint.
  const std::vector<double>& increment(std::size_t k) const { return steps_[k].dx; }
  /// Adds a held step from a checkpoint (this rank's entries of its increment).
  void restore(const StepLoads& loads, std::vector<double> dx_owned);
  /// Forgets every step.
  void clear() { steps_.clear(); }

 private:
  struct Step {
    StepLoads loads;
    std::vector<double> dx;  // this rank's entries of the increment (m, rad)
  };
  std::size_t index_of(const StepLoads& loads) const;  ///< size() when none is held
  std::size_t capacity_;
  std::vector<Step> steps_;
};

}  // namespace aspi::pipeline
