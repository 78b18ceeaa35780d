// Plain inputs of a pipeline analysis: pipe, mesh, soil springs per station, loads and stages.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/alignment.hpp"
#include "pipeline/beam_element.hpp"
#include "pipeline/ground_movement.hpp"
#include "pipeline/load_stage.hpp"
#include "pipeline/soil_spring.hpp"
#include "pipeline/steel_law.hpp"

namespace aspi::pipeline {

/// Largest rotation (rad) for which the moderate-rotation (von Karman) element (PipeBeamElement)
/// is valid: of each element's chord in the fixed-frame element (geometry nonlinear), of its
/// ends against the corotated frame in the corotational one; beyond it results must not be
/// trusted (outputs warn).
constexpr double kChordRotationLimit = 0.3;

/// Makes the soil spring of one direction at chainage x (m); zones by chainage live in the
/// factory. An empty factory means no spring in that direction.
using SpringFactory = std::function<std::unique_ptr<SoilSpring>(double x)>;

/// Everything PipelineAnalysis needs. Chainage x runs from 0 at the first node to `length`.
struct PipelineSetup {
  double length = 100.0;  ///< pipe length (m)
  int elements = 100;     ///< number of beam elements (-)
  PipeProperties pipe;
  /// Steel law of the fibres; elastic (the default) uses the closed-form section.
  SteelLaw steel;
  int fibres = 16;  ///< fibres around the wall per integration point (-), >= 8 when plastic
  /// linear: small-strain beam; nonlinear: von Karman membrane strain in each element's initial
  /// frame (PipeBeamElement), moderate rotations; corotational: the same element in a frame
  /// that follows it (CorotationalBeamElement), large displacements and rotations, the
  /// rotation dofs then being total rotation vectors.
  enum class Geometry { linear, nonlinear, corotational };
  Geometry geometry = Geometry::linear;
  /// Centreline; empty: straight along +x. When set, `length` must equal its path length.
  Alignment alignment;
  /// Soil springs per station in the node's local frame (axial, lateral, vertical).
  SpringFactory axial, lateral, vertical;
  GroundMovement ground;
  std::vector<LoadStage> stages;
  /// What the analysis was read from (the app: the case file's text); a checkpoint resumes only
  /// an analysis of the same inputs, with its mesh, pipe, loads, ground movement and ends.
  std::string input_digest;
  /// Fixed dofs (ux uy uz rx ry rz) at the first and last node. Torsion is held at the first
  /// node by default: no soil spring restrains it.
  std::array<bool, 6> fixed_start{false, false, false, true, false, false};
  std::array<bool, 6> fixed_end{false, false, false, false, false, false};
  /// Prescribed end movement of the held dofs at ground factor 1, in the global axes of the dofs:
  /// ux uy uz (m), rx ry rz (rad), right-hand rule. A held dof follows ground_factor times its
  /// value (the stage's ground-movement multiplier), so a remote end moves with the ground
  /// pattern; 0 holds it in place. Nonzero only where fixed_start / fixed_end hold the dof.
  std::array<double, 6> prescribed_start{0, 0, 0, 0, 0, 0};
  std::array<double, 6> prescribed_end{0, 0, 0, 0, 0, 0};
  /// Value of held dof c (0..5) of the first (`end` false) or last node at ground factor `gf`
  /// (m or rad).
  double prescribed(bool end, int c, double gf) const {
    return gf * (end ? prescribed_end[c] : prescribed_start[c]);
  }
  /// True when some prescribed end movement is nonzero.
  bool moves_ends() const {
    for (int c = 0; c < 6; ++c)
      if (prescribed_start[c] != 0.0 || prescribed_end[c] != 0.0) return true;
    return false;
  }
  std::string options_prefix;  ///< PETSc options prefix of the solver (e.g. "pipe_")
  /// Keep the profile at the end of every stage (stage_profiles(); tests and short studies):
  /// off by default, since thousands of cycles would keep thousands of profiles.
  bool keep_stage_profiles = false;
  /// Solver options of the case (name without the leading '-' and the prefix, value; "" for a
  /// flag). They are defaults: the same option given on the command line or in PETSC_OPTIONS
  /// wins.
  std::vector<std::pair<std::string, std::string>> petsc_options;
  void validate() const;  ///< throws std::invalid_argument naming the bad input
};

}  // namespace aspi::pipeline
