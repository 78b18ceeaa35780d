// Ground movement patterns: displacement of the far end of the springs against chainage.
#include "pipeline/ground_movement.hpp"

#include <cmath>

namespace aspi::pipeline {

namespace {

/// The pattern's amplitude at chainage x (m) for ground factor 1 (m).
double amplitude(const GroundMovement& g, double x) {
  const double tol = 1e-9 * (1.0 + std::abs(x));
  switch (g.kind) {
    case GroundMovement::Kind::none:
      return 0.0;
    case GroundMovement::Kind::block:
      // A node exactly on an edge carries half the movement: half its tributary length lies in
      // the moving block.
      if (std::abs(x - g.x_start) <= tol || std::abs(x - g.x_end) <= tol) return 0.5 * g.delta;
      return (x > g.x_start && x < g.x_end) ? g.delta : 0.0;
    case GroundMovement::Kind::step:
      if (std::abs(x - g.x_start) <= tol) return 0.0;
      return x < g.x_start ? -0.5 * g.delta : 0.5 * g.delta;
  }  // switch (g.kind)
  return 0.0;
}

}  // namespace

std::array<double, 3> GroundMovement::at(double x) const {
  std::array<double, 3> g{0.0, 0.0, 0.0};
  g[component] = amplitude(*this, x);
  return g;
}

}  // namespace aspi::pipeline
