// Envelopes of a pipeline run fed step by step: extremes with chainage and step, strain
// utilisation (CSA Z662 Annex C compressive by default), and per-node envelopes along the pipe.
#pragma once

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include <vector>

#include "pipeline/beam_element.hpp"
#include "pipeline/pipeline_analysis.hpp"
#include "pipeline/results/strain_limits.hpp"

namespace aspi::pipeline::results {

/// When an increment converged: its 1-based number in the run, its stage (0-based) and cycle.
struct StepTag {
  int step = 0;
  int stage = 0;
  int cycle = 0;  ///< 0 outside cycles
};

/// The extreme of one quantity over the run, where (chainage) and when it happened.
struct Extreme {
  double value = 0.0;  ///< in the quantity's SI unit
  double x = 0.0;      ///< chainage (m)
  StepTag at;
  bool set = false;
  /// Takes (v, x, at) when there is no value yet or when better(v, value) by more than round-off
  /// (1e-9 relative). Of equal extremes (a restrained stretch's plateau, a load held over steps)
  /// the first is kept, so that where and when never depend on round-off (nor on the ranks).
  template <class Better>
  void offer(double v, double x_m, const StepTag& t, Better better) {
    if (!set ||
        (better(v, value) && std::abs(v - value) > 1e-9 * std::max(std::abs(v), std::abs(value)))) {
      value = v;
      x = x_m;
      at = t;
      set = true;
    }
  }
  nlohmann::json save() const;
  static Extreme load(const nlohmann::json& j);
};

/// Strain of the checks and envelopes: the extreme-fibre axial strain with bending less the free
/// strain alpha dT - nu sigma_h / E of the step's loads (m/m, tension +), so that a fully
/// restrained hot pipe is in compression and an unrestrained one is strain free.
double mechanical_strain(const pipeline::PipeProperties& pipe, const pipeline::StepRecord& r,
                         double total_strain);

/// The compressive strain limit (m/m, magnitude) at internal pressure p (Pa): the case's value,
/// or CSA Z662 Annex C for the pipe at p.
double compressive_limit(const pipeline::PipeProperties& pipe, const StrainLimits& limits,
                         double p);

/// Envelopes over every converged increment, fed by the analysis' observer (rank 0): extremes of
/// the mechanical strain (tension +), axial force (N, tension +), von Mises stress (Pa) and
/// bending strain (m/m); the utilisation of the strain limits; the largest end displacements;
/// and per node the extremes of axial force and strain and the largest von Mises stress.
class PipelineEnvelopes {
 public:
  PipelineEnvelopes(pipeline::PipeProperties pipe, StrainLimits limits);

  void add(const StepTag& at, const pipeline::StepRecord& r, const pipeline::Profile& p);

  Extreme tensile_strain;               ///< largest mechanical strain (m/m)
  Extreme compressive_strain;           ///< smallest (most compressive) mechanical strain (m/m)
  Extreme N_max, N_min;                 ///< axial force (N)
  Extreme sigma_vm;                     ///< von Mises stress (Pa)
  Extreme eps_bending;                  ///< bending strain (D/2)|kappa| (m/m)
  Extreme tensile_utilisation;          ///< strain / tensile limit (-); unset without a limit
  Extreme compressive_utilisation;      ///< |compressive strain| / limit at the step's pressure (-)
  double compressive_limit_used = 0.0;  ///< limit (m/m) at the governing utilisation
  Extreme start_ux, end_ux;  ///< largest-magnitude axial displacement of the ends (m), signed

  /// Per node (chainage x_m) over every step: axial force (N), mechanical strain (m/m), von
  /// Mises stress (Pa) and axial displacement (m) extremes.
  std::vector<double> x_m, N_max_node, N_min_node, eps_max_node, eps_min_node, sigma_vm_node,
      ux_max_node, ux_min_node;
  /// Per node, the largest utilisation of the tensile (0 without a limit) and compressive
  /// strain limits (-), each step against its own limit.
  std::vector<double> tensile_utilisation_node, compressive_utilisation_node;

  const StrainLimits& limits() const { return limits_; }
  /// State for a checkpoint, and back (same pipe and limits).
  nlohmann::json save() const;
  void load(const nlohmann::json& j);

 private:
  pipeline::PipeProperties pipe_;
  StrainLimits limits_;
};

}  // namespace aspi::pipeline::results
