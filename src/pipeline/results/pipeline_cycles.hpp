// Per-cycle envelopes of a cycling pipeline (thermal start-up/shut-down) and the shakedown or
// ratcheting verdict from the pipeline walking per cycle.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

#include "pipeline/beam_element.hpp"
#include "pipeline/pipeline_analysis.hpp"
#include "pipeline/results/pipeline_envelopes.hpp"
#include "pipeline/results/strain_limits.hpp"

namespace aspi::pipeline::results {

/// One load cycle (StepRecord::cycle k >= 1): peaks over its increments and its end state.
struct CycleEnvelope {
  int cycle = 0;
  int first_step = 0, last_step = 0;    ///< 1-based increments of the run (-)
  double eps_max = 0.0, eps_min = 0.0;  ///< extreme mechanical strain (m/m), tension +
  double N_max = 0.0, N_min = 0.0;      ///< extreme axial force (N), tension +
  double sigma_vm_max = 0.0;            ///< largest von Mises stress (Pa)
  double eps_bending_max = 0.0;         ///< largest bending strain (m/m)
  double ux_start = 0.0,
         ux_end = 0.0;  ///< axial displacement of both pipe ends at the cycle end (m)
  /// Walking: change of the ends' axial displacement (m) from the previous cycle's end (the
  /// state before the first cycle, or the unloaded pipe, for cycle 1).
  double walk_start = 0.0, walk_end = 0.0;
  /// Largest change of any node's translation |u - u_prev| (m) between the same states.
  double du_max = 0.0;
  nlohmann::json save() const;
  static CycleEnvelope load(const nlohmann::json& j);
};

/// Cyclic response over the closed cycles: "shakedown" or "ratcheting" by CyclicCriterion on
/// du_max, "undetermined" with one cycle, "" with none.
std::string cyclic_response(const std::vector<CycleEnvelope>& cycles, const CyclicCriterion& c);

/// Fed by the observer (rank 0) after every increment: opens a cycle at its first increment,
/// takes the peaks of every increment, keeps the state at each stage end as the candidate cycle
/// end, and closes the cycle when an increment of another cycle arrives or at finish(). Only two
/// displacement fields are held, whatever the number of cycles.
class PipelineCycles {
 public:
  explicit PipelineCycles(pipeline::PipeProperties pipe);

  void add(const StepTag& at, const pipeline::StepRecord& r, const pipeline::Profile& p);
  /// Closes the open cycle (call after the last increment).
  void finish();

  const std::vector<CycleEnvelope>& cycles() const { return cycles_; }

  nlohmann::json save() const;
  void load(const nlohmann::json& j);

 private:
  void close();

  pipeline::PipeProperties pipe_;
  std::vector<CycleEnvelope> cycles_;  // closed cycles
  CycleEnvelope open_;                 // the cycle being accumulated (cycle 0: none)
  bool open_has_end_ = false;          // open_ has seen a stage end
  // Translations (ux uy uz per node, m) at the open cycle's candidate end and at the reference
  // state (the last closed cycle's end, or the last stage end before the first cycle).
  std::vector<std::array<double, 3>> end_u_, ref_u_;
};

}  // namespace aspi::pipeline::results
