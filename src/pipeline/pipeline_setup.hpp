// Plain inputs of a pipeline analysis: pipe, mesh, soil springs per station, loads and stages.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/beam_element.hpp"
#include "pipeline/ground_movement.hpp"
#include "pipeline/load_stage.hpp"
#include "pipeline/soil_spring.hpp"

namespace aspi::pipeline {

/// Makes the soil spring of one direction at chainage x (m); zones by chainage live in the
/// factory. An empty factory means no spring in that direction.
using SpringFactory = std::function<std::unique_ptr<SoilSpring>(double x)>;

/// Everything PipelineAnalysis needs. Chainage x runs from 0 at the first node to `length`.
struct PipelineSetup {
  double length = 100.0;  ///< pipe length (m)
  int elements = 100;     ///< number of beam elements (-)
  PipeProperties pipe;
  SpringFactory axial, lateral, vertical;  ///< soil springs per station (x, y, z)
  GroundMovement ground;
  std::vector<LoadStage> stages;
  /// Fixed dofs (ux uy uz rx ry rz) at the first and last node. Torsion is held at the first
  /// node by default: no soil spring restrains it.
  std::array<bool, 6> fixed_start{false, false, false, true, false, false};
  std::array<bool, 6> fixed_end{false, false, false, false, false, false};
  std::string options_prefix;  ///< PETSc options prefix of the solver (e.g. "pipe_")
  void validate() const;       ///< throws std::invalid_argument naming the bad input
};

}  // namespace aspi::pipeline
