// Ground movement patterns: displacement of the far end of the springs against chainage.
#include "pipeline/ground_movement.hpp"

#include <cmath>

namespace aspi::pipeline {

double GroundMovement::at(double x) const {
  const double tol = 1e-9 * (1.0 + std::abs(x));
  switch (kind) {
    case Kind::none:
      return 0.0;
    case Kind::block:
      // A node exactly on an edge carries half the movement: half its tributary length lies in
      // the moving block.
      if (std::abs(x - x_start) <= tol || std::abs(x - x_end) <= tol) return 0.5 * delta;
      return (x > x_start && x < x_end) ? delta : 0.0;
    case Kind::step:
      if (std::abs(x - x_start) <= tol) return 0.0;
      return x < x_start ? -0.5 * delta : 0.5 * delta;
  }  // switch (kind)
  return 0.0;
}

}  // namespace aspi::pipeline
