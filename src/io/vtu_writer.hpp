// VTK XML writers for ParaView: a polyline (pipe centreline) or a point set (DEM particles) as an
// ASCII UnstructuredGrid (.vtu) with point data, and a PVD collection of such files over time.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace aspi::io {

/// One data array of the points: `components` values per point (1 scalar, 3 vector), point by
/// point, in the unit its name says (`axial_force_kN`, `displacement_m`).
struct VtuArray {
  std::string name;
  int components = 1;
  std::vector<double> values;  ///< points x components values
};

/// An UnstructuredGrid of `points` (m, global x y z) joined in order by line cells (VTK_LINE),
/// with `point_data` arrays, written as ASCII (Float64, "%.10g"). A wrong array size or an empty
/// or duplicate name is std::invalid_argument; a NaN or infinite value is core::ComputationError
/// naming the array. `vectors` names the array ParaView shows as the active vectors ("" none).
std::string vtu_polyline(const std::vector<std::array<double, 3>>& points,
                         const std::vector<VtuArray>& point_data, const std::string& vectors = "");

/// The same file for a set of `points` without cells (particles: ParaView shows them as points
/// or glyphs); the same checks as vtu_polyline.
std::string vtu_points(const std::vector<std::array<double, 3>>& points,
                       const std::vector<VtuArray>& point_data, const std::string& vectors = "");

/// One dataset of a collection: a time value (any unit: load factor, step, ...) and its file,
/// relative to the .pvd file.
struct PvdEntry {
  double time = 0.0;
  std::string file;
};

/// A ParaView Data collection (.pvd) listing `entries` in order.
std::string pvd_collection(const std::vector<PvdEntry>& entries);

}  // namespace aspi::io
