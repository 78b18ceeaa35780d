// Ground displacement patterns applied at the far end of the soil springs (docs/theory.md section
// 7, O'Rourke and Nordberg's longitudinal and transverse PGD patterns, Newmark-Hall fault
// crossing).
#pragma once

#include <array>
#include <vector>

namespace aspi::pipeline {

/// One ground displacement pattern along the pipe. Chainage x (m) runs along the pipe; the
/// displacement is in the pipe's local frame [axial (+x, along increasing chainage), lateral
/// (+y), vertical (+z, up)] (m). Every pattern but `table` is linear in the ground factor: its
/// displacement at factor f is f times its shape below. At a node exactly on the edge of a
/// zone where the pattern jumps (block edges, the toe of a ramp), half the jump is applied: half
/// the node's tributary length lies in the moving ground.
struct GroundPattern {
  enum class Kind {
    /// uniform delta over x_start < x < x_end (longitudinal block, component 0, or transverse
    /// block of width x_end - x_start, component 1 or 2)
    block,
    /// linear rise from 0 at x_start to delta at x_end, 0 outside (O'Rourke's ramp: the
    /// displacement drops back to 0 at the toe x_end)
    ramp,
    /// one-minus-cosine bell 0.5 delta (1 - cos(2 pi (x - x_start)/(x_end - x_start))) over the
    /// zone, 0 outside: smooth, zero with zero slope at both ends (longitudinal sinusoidal or
    /// transverse distributed PGD)
    cosine,
    /// half sine delta sin(pi (x - x_start)/(x_end - x_start)) over the zone, 0 outside
    half_sine,
    /// -delta/2 before x_start, +delta/2 after it, 0 at it (transverse step)
    step,
    /// fault crossing at chainage x_start: the ground beyond it moves by delta along the fault
    /// trace, which makes the angle `angle` (beta) with the pipe axis, measured from +x towards
    /// +y: axial delta cos(beta), lateral delta sin(beta), plus `vertical` (dip-slip, up +). The
    /// offset is spread linearly over the fault width `width`, centred on x_start.
    fault,
    /// displacement `values` in `component` against chainage `table_x` and load factor
    /// `table_factor`, interpolated bilinearly; the ground factor is the table's load-factor axis
    /// (not a multiplier). Outside the axes the nearest values hold.
    table,
  };
  Kind kind = Kind::block;
  int component = 0;            ///< 0 axial, 1 lateral (y), 2 vertical (z); unused by `fault`
  double x_start = 0.0;         ///< zone start, step or fault chainage (m)
  double x_end = 0.0;           ///< zone end (m) for block, ramp, cosine, half_sine
  double delta = 0.0;           ///< amplitude (m); the offset along the fault trace for `fault`
  double width = 0.0;           ///< fault width over which the offset is spread (m), > 0
  double angle = 0.0;           ///< fault: crossing angle beta between pipe and fault trace (rad)
  double vertical = 0.0;        ///< fault: vertical (dip-slip) offset of the far side (m), up +
  std::vector<double> table_x;  ///< table chainages (m), strictly increasing, >= 2
  std::vector<double> table_factor;  ///< table load factors (-), strictly increasing, >= 2
  /// table displacements (m), row by load factor: values[i_factor * table_x.size() + i_x]
  std::vector<double> values;

  /// Displacement at chainage x (m) for ground factor `factor` (m), local frame.
  std::array<double, 3> at(double x, double factor) const;
  /// Throws std::invalid_argument naming the problem if the pattern is not inside a pipe of
  /// length `length` (m) or its widths are not > 0.
  void validate(double length) const;
};

/// The ground movement of a pipeline: the sum of a list of patterns (empty: none).
class GroundMovement {
 public:
  using Kind = GroundPattern::Kind;
  GroundMovement() = default;
  /// A single pattern (kind, component, x_start, x_end, delta), as in a brace initialiser.
  GroundMovement(Kind kind, int component, double x_start, double x_end, double delta);
  explicit GroundMovement(std::vector<GroundPattern> patterns);

  void add(GroundPattern pattern) { patterns_.push_back(std::move(pattern)); }
  const std::vector<GroundPattern>& patterns() const { return patterns_; }
  bool empty() const { return patterns_.empty(); }

  /// Ground displacement at chainage x (m) for ground factor 1 (m), in the pipe's local frame
  /// there: [axial (along increasing chainage), lateral, vertical (up)].
  std::array<double, 3> at(double x) const { return at(x, 1.0); }
  /// The same at ground factor `factor` (-): the sum of the patterns' displacements.
  std::array<double, 3> at(double x, double factor) const;
  /// Validates every pattern for a pipe of length `length` (m); throws std::invalid_argument.
  void validate(double length) const;

 private:
  std::vector<GroundPattern> patterns_;
};

}  // namespace aspi::pipeline
