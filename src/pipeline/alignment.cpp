// Pipeline alignment: legs and tangent arcs, positions and tangents by chainage.
#include "pipeline/alignment.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace aspi::pipeline {

namespace {

using V3 = std::array<double, 3>;
V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 add(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V3 mul(double s, const V3& a) { return {s * a[0], s * a[1], s * a[2]}; }
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const V3& a) { return std::sqrt(dot(a, a)); }

}  // namespace

Alignment::Alignment(std::vector<AlignmentVertex> vertices) : vertices_(std::move(vertices)) {
  const int n = static_cast<int>(vertices_.size());
  if (n < 2) throw std::invalid_argument("an alignment needs at least two vertices");
  std::vector<V3> p(n), d(n - 1);
  std::vector<double> leg(n - 1);
  for (int i = 0; i < n; ++i) p[i] = {vertices_[i].x, vertices_[i].y, vertices_[i].z};
  for (int i = 0; i + 1 < n; ++i) {
    const V3 v = sub(p[i + 1], p[i]);
    leg[i] = norm(v);
    if (!(leg[i] > 0.0))
      throw std::invalid_argument("alignment vertices " + std::to_string(i + 1) + " and " +
                                  std::to_string(i + 2) + " coincide");
    d[i] = mul(1.0 / leg[i], v);
  }
  // Tangent length of each interior vertex's arc.
  std::vector<double> T(n, 0.0), phi(n, 0.0);
  for (int i = 1; i + 1 < n; ++i) {
    const double R = vertices_[i].bend_radius;
    if (!(R >= 0.0))
      throw std::invalid_argument("bend radius of vertex " + std::to_string(i + 1) + " is < 0");
    phi[i] = std::acos(std::clamp(dot(d[i - 1], d[i]), -1.0, 1.0));
    if (R > 0.0 && phi[i] > 1e-12) T[i] = R * std::tan(0.5 * phi[i]);
    if (phi[i] > 3.14159265358979 - 1e-6)
      throw std::invalid_argument("alignment turns back on itself at vertex " +
                                  std::to_string(i + 1));
  }
  for (int i = 0; i + 1 < n; ++i)
    if (T[i] + T[i + 1] > leg[i] * (1.0 + 1e-12))
      throw std::invalid_argument("the bends at vertices " + std::to_string(i + 1) + " and " +
                                  std::to_string(i + 2) + " do not fit on their leg (tangent " +
                                  "lengths " + std::to_string(T[i] + T[i + 1]) + " m > leg " +
                                  std::to_string(leg[i]) + " m)");
  double s = 0.0;
  for (int i = 0; i + 1 < n; ++i) {
    Segment line;
    line.s0 = s;
    line.a = add(p[i], mul(T[i], d[i]));
    line.d = d[i];
    line.length = leg[i] - T[i] - T[i + 1];
    if (line.length > 0.0) {
      segments_.push_back(line);
      s += line.length;
    }
    const int v = i + 1;
    if (v + 1 < n && T[v] > 0.0) {
      Segment arc;
      arc.arc = true;
      arc.s0 = s;
      arc.R = vertices_[v].bend_radius;
      arc.a = sub(p[v], mul(T[v], d[i]));
      arc.d = d[i];
      // Unit normal towards the centre: the part of the outgoing leg normal to the incoming one.
      const V3 perp = sub(d[v], mul(dot(d[v], d[i]), d[i]));
      arc.n = mul(1.0 / norm(perp), perp);
      arc.c = add(arc.a, mul(arc.R, arc.n));
      arc.length = arc.R * phi[v];
      segments_.push_back(arc);
      s += arc.length;
    }
  }
}

double Alignment::length() const {
  return segments_.empty() ? 0.0 : segments_.back().s0 + segments_.back().length;
}

const Alignment::Segment& Alignment::segment(double s) const {
  auto it = std::upper_bound(segments_.begin(), segments_.end(), s,
                             [](double v, const Segment& g) { return v < g.s0; });
  return it == segments_.begin() ? segments_.front() : *(it - 1);
}

std::array<double, 3> Alignment::position(double s) const {
  if (segments_.empty()) return {s, 0.0, 0.0};
  const Segment& g = segment(s);
  const double ds = s - g.s0;
  if (!g.arc) return add(g.a, mul(ds, g.d));
  const double a = ds / g.R;
  // p(a) = c - R n cos a + R d sin a: starts at the tangent point, heading along d.
  return add(g.c, add(mul(-g.R * std::cos(a), g.n), mul(g.R * std::sin(a), g.d)));
}

std::array<double, 3> Alignment::tangent(double s) const {
  if (segments_.empty()) return {1.0, 0.0, 0.0};
  const Segment& g = segment(s);
  if (!g.arc) return g.d;
  const double a = (s - g.s0) / g.R;
  return add(mul(std::cos(a), g.d), mul(std::sin(a), g.n));
}

}  // namespace aspi::pipeline
