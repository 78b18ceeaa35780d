// Output choices of a pipeline case: which steps get profiles and VTU files, strain limits, and
// the shakedown/ratcheting criterion (case keys `output:` and `strain_limits:`).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "io/input_node.hpp"
#include "pipeline/load_stage.hpp"

namespace aspi::pipeline {
struct StepRecord;  // pipeline/pipeline_analysis.hpp (kept out of the case reader's headers)
}  // namespace aspi::pipeline

namespace aspi::app {

/// Steps at which a field output (profiles.csv rows, a VTU file) is written.
struct OutputSchedule {
  enum class Kind { none, final_step, stage_ends, cycle_ends, every_n_steps };
  Kind kind = Kind::stage_ends;
  int every = 1;  ///< steps between outputs for every_n_steps (-), >= 1
  static const std::vector<std::string>& names();  ///< "none", "final", ... as in case files
};

/// Strain limits of the strain checks (m/m, magnitudes).
struct StrainLimits {
  /// Tensile strain limit (m/m); NaN when the case gives none (no tensile check).
  double tensile = std::numeric_limits<double>::quiet_NaN();
  /// Compressive strain limit (m/m, magnitude); NaN for CSA Z662 Annex C at each step's pressure.
  double compressive = std::numeric_limits<double>::quiet_NaN();
  /// Specified minimum yield strength (Pa) for the CSA cap of the hoop stress; NaN: no cap.
  double yield_strength = std::numeric_limits<double>::quiet_NaN();
  bool csa_compressive() const { return !(compressive > 0.0); }
};

/// Shakedown against ratcheting: with d_k the largest translational displacement change (m) of
/// any node from the end of cycle k-1 to the end of cycle k, the response ratchets when the last
/// cycle's d_N > ratio d_1 and d_N > floor; it shakes down otherwise (undetermined with fewer
/// than two cycles).
struct CyclicCriterion {
  double ratio = 0.05;  ///< last-cycle over first-cycle increment (-)
  double floor = 1e-5;  ///< absolute floor (m) per cycle: 0.01 mm
};

/// Everything `output:` and `strain_limits:` choose.
struct PipelineOutputOptions {
  OutputSchedule profiles;  ///< rows of profiles.csv (default stage_ends)
  OutputSchedule vtu;       ///< vtu/step_NNNNNN.vtu files listed in pipeline.pvd (stage_ends)
  StrainLimits strain_limits;
  CyclicCriterion cyclic;
};

/// Reads the root keys
///   output:        {profiles: stage_ends|cycle_ends|final|none|every_n_steps,
///                   profiles_every: N, vtu: (same choices), vtu_every: N,
///                   ratcheting_ratio: 0.05, ratcheting_floor: 0.01 mm}
///   strain_limits: {tensile: 2 %, compressive: csa_z662 | 0.8 %, yield_strength: 415 MPa}
/// A strain is a plain number in m/m (0.02) or a percentage with the sign `%` ("2 %"), in
/// (0, 20 %]. `*_every: N` alone means every_n_steps; with another choice it is an error.
/// Both keys are optional (defaults above). Errors are core::InputError at the key.
PipelineOutputOptions read_pipeline_outputs(const io::InputNode& root);

/// Where a converged increment sits in the load programme, from the stages' cycle numbers.
struct StepPlace {
  bool stage_end = false;   ///< the last increment of its stage (load factor 1)
  bool cycle_end = false;   ///< stage end of a cycle (> 0) that the next stage does not continue
  bool final_step = false;  ///< the last increment of the run
  int cycle = 0;            ///< the increment's load cycle (0 outside cycles)
};
StepPlace step_place(const pipeline::StepRecord& r, const std::vector<pipeline::LoadStage>& stages);

/// True when `schedule` writes at the `step`-th (1-based) converged increment at `place`.
/// cycle_ends writes the ends of cycles and of the stages outside cycles; every schedule but
/// none writes the final step.
bool output_due(const OutputSchedule& schedule, int step, const StepPlace& place);

}  // namespace aspi::app
