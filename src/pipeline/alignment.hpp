// Pipeline alignment: a polyline in plan and profile with optional circular bends at its
// vertices, node positions by chainage and local frames.
#pragma once

#include <array>
#include <vector>

namespace aspi::pipeline {

/// One vertex of the alignment (global coordinates: x east, y north, z up; m).
struct AlignmentVertex {
  double x = 0.0, y = 0.0, z = 0.0;  ///< position (m)
  /// Radius of the circular arc tangent to both legs at an interior vertex (m); 0 = a sharp
  /// vertex (mitre bend). Ignored at the two end vertices.
  double bend_radius = 0.0;
};

/// The pipe's centreline: straight legs between vertices, each interior vertex with a bend
/// radius replaced by the arc (in the plane of its two legs) that is tangent to both legs, so
/// the arc starts R tan(phi/2) before the vertex (phi the deflection angle). Chainage s runs
/// from 0 at the first vertex along the path. An empty alignment is straight along +x from the
/// origin with unlimited length.
class Alignment {
 public:
  Alignment() = default;
  /// Throws std::invalid_argument for fewer than two vertices, coincident vertices, a negative
  /// radius, or bends whose tangent lengths do not fit on their legs.
  explicit Alignment(std::vector<AlignmentVertex> vertices);
  bool empty() const { return segments_.empty(); }
  double length() const;                           ///< path length (m); 0 when empty
  std::array<double, 3> position(double s) const;  ///< point at chainage s (m)
  std::array<double, 3> tangent(double s) const;   ///< unit tangent at chainage s
  const std::vector<AlignmentVertex>& vertices() const { return vertices_; }

 private:
  struct Segment {
    double s0 = 0.0, length = 0.0;
    std::array<double, 3> a{}, d{};  // line: start point and direction; arc: start and d_in
    bool arc = false;
    std::array<double, 3> c{}, n{};  // arc: centre and the unit normal towards it
    double R = 0.0;
  };
  const Segment& segment(double s) const;
  std::vector<AlignmentVertex> vertices_;
  std::vector<Segment> segments_;
};

}  // namespace aspi::pipeline
