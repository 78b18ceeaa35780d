// Output choices of a pipeline case: which steps get profiles and VTU files, strain limits, and
// the shakedown/ratcheting criterion (case keys `output:` and `strain_limits:`).
#pragma once

#include <string>
#include <vector>

#include "io/input_node.hpp"
#include "pipeline/load_stage.hpp"
#include "pipeline/results/strain_limits.hpp"

namespace aspi::pipeline {
struct StepRecord;  // pipeline/pipeline_analysis.hpp (kept out of the case reader's headers)
}  // namespace aspi::pipeline

namespace aspi::cases {

/// Steps at which a field output (profiles.csv rows, a VTU file) is written.
struct OutputSchedule {
  enum class Kind { none, final_step, stage_ends, cycle_ends, every_n_steps };
  Kind kind = Kind::stage_ends;
  int every = 1;  ///< steps between outputs for every_n_steps (-), >= 1
  static const std::vector<std::string>& names();  ///< "none", "final", ... as in case files
};

/// Everything `output:` and `strain_limits:` choose.
struct PipelineOutputOptions {
  OutputSchedule profiles;  ///< rows of profiles.csv (default stage_ends)
  OutputSchedule vtu;       ///< vtu/step_NNNNNN.vtu files listed in pipeline.pvd (stage_ends)
  pipeline::results::StrainLimits strain_limits;
  pipeline::results::CyclicCriterion cyclic;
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

}  // namespace aspi::cases
