// Validation of the pipeline analysis inputs.
#include "pipeline/pipeline_setup.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace aspi::pipeline {

void PipelineSetup::validate() const {
  if (!(length > 0.0)) throw std::invalid_argument("pipeline length must be > 0");
  if (elements < 2) throw std::invalid_argument("pipeline needs at least 2 elements");
  pipe.validate();
  SteelLaw st = steel;
  st.E = pipe.E;  // the fibres use the pipe's modulus
  st.validate();
  if (!steel.elastic() && fibres < 8)
    throw std::invalid_argument("a plastic steel law needs at least 8 fibres around the wall");
  if (!alignment.empty() && std::abs(alignment.length() - length) > 1e-9 * length)
    throw std::invalid_argument("pipeline length " + std::to_string(length) +
                                " m differs from the alignment's path length " +
                                std::to_string(alignment.length()) + " m");
  if (stages.empty()) throw std::invalid_argument("pipeline needs at least one load stage");
  for (const LoadStage& s : stages)
    if (s.steps < 1) throw std::invalid_argument("load stage '" + s.name + "' needs steps >= 1");
  ground.validate(length);
  const char* names[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  for (int c = 0; c < 6; ++c)
    for (int end = 0; end < 2; ++end) {
      const double v = end ? prescribed_end[c] : prescribed_start[c];
      const bool held = end ? fixed_end[c] : fixed_start[c];
      const std::string where = std::string(end ? "end" : "start") + " " + names[c];
      if (!std::isfinite(v))
        throw std::invalid_argument("prescribed " + where + " movement must be finite");
      if (v != 0.0 && !held)
        throw std::invalid_argument("prescribed " + where + " movement on a free dof");
    }
}

}  // namespace aspi::pipeline
