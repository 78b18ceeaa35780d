// Test setup shared by the geometric-nonlinearity checks: a pipe anchored axially at both ends
// on stiff transverse springs, dragged sideways by a fault offset spread over its whole length.
#pragma once

#include <cmath>
#include <memory>

#include "pipeline/pipeline_setup.hpp"

namespace aspi::pipeline::test {

/// A strike-slip fault normal to the pipe (beta = 90 deg) whose offset `delta` (m) is spread
/// over the whole `length` (m) of a pipe of `elements` elements, anchored axially at both ends
/// (torsion held at the start), on lateral springs `k_lateral` and vertical springs 1e10 (N/m
/// per m of pipe), loaded in `steps` increments: the pipe follows the ground as a straight chord.
inline PipelineSetup spread_fault(double length, double delta, int elements,
                                  PipelineSetup::Geometry geometry, double k_lateral, int steps) {
  PipelineSetup s;
  s.length = length;
  s.elements = elements;
  s.geometry = geometry;
  s.lateral = [k_lateral](double) { return std::make_unique<LinearSpring>(k_lateral); };
  s.vertical = [](double) { return std::make_unique<LinearSpring>(1e10); };
  GroundPattern fault;
  fault.kind = GroundPattern::Kind::fault;
  fault.x_start = 0.5 * length;
  fault.width = length;
  fault.angle = 0.5 * M_PI;
  fault.delta = delta;
  s.ground = GroundMovement({fault});
  s.fixed_start = {true, false, false, true, false, false};
  s.fixed_end = {true, false, false, false, false, false};
  s.stages = {LoadStage{"fault", 0.0, 0.0, 1.0, steps}};
  return s;
}

}  // namespace aspi::pipeline::test
