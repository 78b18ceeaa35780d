// Validation of the pipeline analysis inputs.
#include "pipeline/pipeline_setup.hpp"

#include <cmath>
#include <stdexcept>

namespace aspi::pipeline {

void PipelineSetup::validate() const {
  if (!(length > 0.0)) throw std::invalid_argument("pipeline length must be > 0");
  if (elements < 2) throw std::invalid_argument("pipeline needs at least 2 elements");
  pipe.validate();
  if (stages.empty()) throw std::invalid_argument("pipeline needs at least one load stage");
  for (const LoadStage& s : stages)
    if (s.steps < 1) throw std::invalid_argument("load stage '" + s.name + "' needs steps >= 1");
  if (ground.component < 0 || ground.component > 2)
    throw std::invalid_argument("ground movement component must be 0 (x), 1 (y) or 2 (z)");
  if (ground.kind == GroundMovement::Kind::block && !(ground.x_end > ground.x_start))
    throw std::invalid_argument("ground movement block needs x_end > x_start");
}

}  // namespace aspi::pipeline
