// VTK XML UnstructuredGrid (ASCII) of a polyline with point data, and PVD time collections.
#include "io/vtu_writer.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "core/errors.hpp"
#include "io/xml_escape.hpp"

namespace aspi::io {

namespace {

constexpr int kVtkLine = 3;  // VTK cell type of a two-node line

void append_number(std::string& out, double v, const std::string& array) {
  if (!std::isfinite(v)) throw core::ComputationError("VTU array '" + array + "'", "NaN or inf");
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  out += buffer;
}

void append_values(std::string& out, const std::vector<double>& values, int per_line,
                   const std::string& array) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    out += (i % per_line == 0) ? "\n          " : " ";
    append_number(out, values[i], array);
  }
  out += "\n        ";
}

// The grid of `points` joined by line cells (lines true) or without cells; `writer` names the
// caller in the argument errors.
std::string vtu_grid(const std::vector<std::array<double, 3>>& points,
                     const std::vector<VtuArray>& point_data, const std::string& vectors,
                     bool lines, const std::string& writer) {
  const std::size_t n = points.size();
  std::set<std::string> names;
  for (const VtuArray& a : point_data) {
    if (a.name.empty() || !names.insert(a.name).second)
      throw std::invalid_argument(writer + ": empty or duplicate array name '" + a.name + "'");
    if (a.components < 1 || a.values.size() != n * static_cast<std::size_t>(a.components))
      throw std::invalid_argument(writer + ": array '" + a.name + "' has " +
                                  std::to_string(a.values.size()) + " values for " +
                                  std::to_string(n) + " points");
  }
  const std::size_t cells = lines && n > 1 ? n - 1 : 0;
  std::string s =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n"
      "  <UnstructuredGrid>\n"
      "    <Piece NumberOfPoints=\"" +
      std::to_string(n) + "\" NumberOfCells=\"" + std::to_string(cells) + "\">\n";
  s += "      <PointData";
  if (!vectors.empty()) s += " Vectors=\"" + xml_escape(vectors) + "\"";
  s += ">\n";
  for (const VtuArray& a : point_data) {
    s += "        <DataArray type=\"Float64\" Name=\"" + xml_escape(a.name) +
         "\" NumberOfComponents=\"" + std::to_string(a.components) + "\" format=\"ascii\">";
    append_values(s, a.values, 6 * a.components, a.name);
    s += "</DataArray>\n";
  }
  s += "      </PointData>\n      <Points>\n";
  s += "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" "
       "format=\"ascii\">";
  std::vector<double> xyz;
  xyz.reserve(3 * n);
  for (const auto& p : points) xyz.insert(xyz.end(), p.begin(), p.end());
  append_values(s, xyz, 6, "Points");
  s += "</DataArray>\n      </Points>\n      <Cells>\n";
  std::string connectivity, offsets, types;
  for (std::size_t c = 0; c < cells; ++c) {
    connectivity +=
        (c % 8 == 0 ? "\n          " : " ") + std::to_string(c) + " " + std::to_string(c + 1);
    offsets += (c % 16 == 0 ? "\n          " : " ") + std::to_string(2 * (c + 1));
    types += (c % 32 == 0 ? "\n          " : " ") + std::to_string(kVtkLine);
  }
  s += "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">" + connectivity +
       "\n        </DataArray>\n";
  s += "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">" + offsets +
       "\n        </DataArray>\n";
  s += "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">" + types +
       "\n        </DataArray>\n";
  s += "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  return s;
}

}  // namespace

std::string vtu_polyline(const std::vector<std::array<double, 3>>& points,
                         const std::vector<VtuArray>& point_data, const std::string& vectors) {
  return vtu_grid(points, point_data, vectors, true, "vtu_polyline");
}

std::string vtu_points(const std::vector<std::array<double, 3>>& points,
                       const std::vector<VtuArray>& point_data, const std::string& vectors) {
  return vtu_grid(points, point_data, vectors, false, "vtu_points");
}

std::string pvd_collection(const std::vector<PvdEntry>& entries) {
  std::string s =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const PvdEntry& e : entries) {
    std::string t;
    append_number(t, e.time, "pvd timestep");
    s += "    <DataSet timestep=\"" + t + "\" group=\"\" part=\"0\" file=\"" + xml_escape(e.file) +
         "\"/>\n";
  }
  s += "  </Collection>\n</VTKFile>\n";
  return s;
}

}  // namespace aspi::io
