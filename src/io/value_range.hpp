// Ranges of input values as the input reference writes them ("in (0, 10 m]", ">= 0"), read into
// SI bounds, and the bounds written back for error messages.
#pragma once

#include <limits>
#include <string>

#include "core/dimension.hpp"

namespace aspi::io {

/// The values a key accepts: lo <= v <= hi in SI, each end open or closed; an infinite end is
/// no bound.
struct ValueRange {
  double lo = -std::numeric_limits<double>::infinity();  ///< lower bound (SI)
  double hi = std::numeric_limits<double>::infinity();   ///< upper bound (SI)
  bool lo_inclusive = true;
  bool hi_inclusive = true;

  bool contains(double value) const;
};

/// Reads a range written as in the input reference, for a value of `dimension`:
///   "in (0, 10 m]", "in [0, 45] deg", "in [0.0001 mm, 10 mm]", "in [0, 0.5)" (an interval; a
///   unit after the bracket, or a bound without a unit, takes the other bound's unit)
///   "> 0", ">= 1", "< 0.1 m", "<= 500 K" (one end)
/// A bound of a dimensional value needs a unit unless it is 0. Throws std::invalid_argument
/// saying what is wrong (a schema is a program text: this is a programming error).
ValueRange parse_range(const std::string& text, const core::Dimension& dimension);

/// The bounds as an error message shows them, in a unit already applied ("" for none):
/// "in [0, 90) deg", ">= 0 kPa", "<= 1", "finite" when neither end is bounded.
std::string describe_bounds(double lo, double hi, bool lo_inclusive, bool hi_inclusive,
                            const std::string& unit);

}  // namespace aspi::io
