// A material point that owns its committed and trial states (integrate, then update or revert).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "interface/material_point.hpp"

namespace aspi::interface {

/// Holds one integration point's state for a structural solver: trial() integrates from the
/// committed state; update() commits after global convergence; revert() rolls back. Inside one
/// structural trial a caller may split the increment into substeps: advance() makes the last
/// trial the start of the next (the base), restart() goes back to the committed state.
class MaterialPointState {
 public:
  MaterialPointState(const InterfaceModel& model, double sigma_n0, ExternalState external)
      : model_(&model),
        committed_(model.initial_state(sigma_n0, external)),
        trial_(committed_),
        base_(committed_),
        external_(external) {}

  /// Integrates from the base state to the gradients [u, v]; the result and tangent stay in the
  /// trial state.
  IntegrationStatus trial(double u, double v, TangentRequest request = TangentRequest::consistent) {
    // The step's data live on the stack: a point keeps only what outlives the integration.
    StepData data;
    data.s0 = base_;
    data.s1 = warm_ ? trial_ : base_;  // a repeated trial from the same base starts at the last
    data.s1.gradients = {u, v};
    data.external = external_;
    data.tangent_request = request;
    data.warm_start = warm_;
    data.memory = memory_;
    data.memory_size = memory_size_;
    data.tangent = tangent_;
    const IntegrationStatus status = model_->integrate(data);
    trial_ = data.s1;
    tangent_ = data.tangent;
    memory_ = data.memory;
    memory_size_ = data.memory_size;
    message_ = std::move(data.message);
    warm_ = status != IntegrationStatus::failed;
    return status;
  }
  void update() {
    committed_ = trial_;
    restart();
  }
  void revert() { restart(); }
  /// The last trial becomes the start of the next one (end of a substep); nothing is committed.
  void advance() {
    base_ = trial_;
    warm_ = false;
  }
  /// The next trial starts from `state`, the end of an earlier substep from this committed state.
  void set_base(const PointState& state) {
    base_ = state;
    trial_ = state;
    warm_ = false;
  }
  /// The next trial starts from the committed state again (a new set of substeps).
  void restart() { set_base(committed_); }
  void set_external(const ExternalState& external) { external_ = external; }
  /// Appends the committed state to `out` (gradients, forces, internal variables: a checkpoint).
  void save(std::vector<double>& out) const {
    out.insert(out.end(), committed_.gradients.begin(), committed_.gradients.end());
    out.insert(out.end(), committed_.forces.begin(), committed_.forces.end());
    out.insert(out.end(), committed_.internal.begin(), committed_.internal.end());
  }
  /// Reads back what save() wrote (same model, so the same number of internal variables) and
  /// advances `in` past it; the trial state becomes the restored one.
  void restore(const double*& in) {
    for (double& g : committed_.gradients) g = *in++;
    for (double& f : committed_.forces) f = *in++;
    for (double& q : committed_.internal) q = *in++;
    restart();
  }

  const PointState& committed() const { return committed_; }
  const PointState& trial_state() const { return trial_; }
  const PointState& base() const { return base_; }
  const std::array<double, 4>& tangent() const { return tangent_; }
  const std::string& message() const { return message_; }
  const InterfaceModel& model() const { return *model_; }

 private:
  const InterfaceModel* model_;
  PointState committed_;
  PointState trial_;
  PointState base_;    // start of the next trial: committed_, or the end of the last substep
  bool warm_ = false;  // trial_ came from base_: the next trial may start its iterations there
  ExternalState external_;
  std::array<double, 4> tangent_{};  // d[tau, sigma_n]/d[u, v] of the last trial (Pa/m)
  std::array<double, 16> memory_{};  // the model's warm-start memory (StepData::memory)
  int memory_size_ = 0;
  std::string message_;  // why the last trial failed or was unreliable
};

}  // namespace aspi::interface
