// Ground displacement patterns (docs/theory.md section 7): block, ramp, cosine, half sine, step,
// fault crossing and tables of displacement against chainage and load factor.
#include "pipeline/ground_movement.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/constants.hpp"

namespace aspi::pipeline {

namespace {

/// Index i with axis[i] <= v <= axis[i+1] and the weight of axis[i+1]; clamped at the ends.
void locate(const std::vector<double>& axis, double v, std::size_t& i, double& w) {
  if (v <= axis.front()) {
    i = 0;
    w = 0.0;
    return;
  }
  if (v >= axis.back()) {
    i = axis.size() - 2;
    w = 1.0;
    return;
  }
  i = static_cast<std::size_t>(std::upper_bound(axis.begin(), axis.end(), v) - axis.begin()) - 1;
  w = (v - axis[i]) / (axis[i + 1] - axis[i]);
}

/// Shape of a linear pattern at x for ground factor 1 (m), in its component.
double shape(const GroundPattern& g, double x) {
  const double tol = 1e-9 * (1.0 + std::abs(x));
  const double L = g.x_end - g.x_start;
  const bool at_start = std::abs(x - g.x_start) <= tol, at_end = std::abs(x - g.x_end) <= tol;
  const bool inside = x > g.x_start && x < g.x_end;
  switch (g.kind) {
    case GroundPattern::Kind::block:
      if (at_start || at_end) return 0.5 * g.delta;
      return inside ? g.delta : 0.0;
    case GroundPattern::Kind::ramp:
      if (at_end) return 0.5 * g.delta;
      return inside ? g.delta * (x - g.x_start) / L : 0.0;
    case GroundPattern::Kind::cosine:
      return inside ? 0.5 * g.delta * (1.0 - std::cos(2.0 * core::pi * (x - g.x_start) / L)) : 0.0;
    case GroundPattern::Kind::half_sine:
      return inside ? g.delta * std::sin(core::pi * (x - g.x_start) / L) : 0.0;
    case GroundPattern::Kind::step:
      if (at_start) return 0.0;
      return x < g.x_start ? -0.5 * g.delta : 0.5 * g.delta;
    case GroundPattern::Kind::fault:
    case GroundPattern::Kind::table:
      break;
  }  // switch (g.kind)
  return 0.0;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("ground movement: " + what);
}

}  // namespace

std::array<double, 3> GroundPattern::at(double x, double factor) const {
  std::array<double, 3> g{0.0, 0.0, 0.0};
  if (kind == Kind::fault) {
    const double f = std::clamp((x - (x_start - 0.5 * width)) / width, 0.0, 1.0);
    g = {factor * f * delta * std::cos(angle), factor * f * delta * std::sin(angle),
         factor * f * vertical};
    return g;
  }
  if (kind == Kind::table) {
    std::size_t ix = 0, jf = 0;
    double wx = 0.0, wf = 0.0;
    locate(table_x, x, ix, wx);
    locate(table_factor, factor, jf, wf);
    const std::size_t n = table_x.size();
    auto v = [&](std::size_t j, std::size_t i) { return values[j * n + i]; };
    const double lo = (1.0 - wx) * v(jf, ix) + wx * v(jf, ix + 1);
    const double hi = (1.0 - wx) * v(jf + 1, ix) + wx * v(jf + 1, ix + 1);
    g[component] = (1.0 - wf) * lo + wf * hi;
    return g;
  }
  g[component] = factor * shape(*this, x);
  return g;
}

void GroundPattern::validate(double length) const {
  require(component >= 0 && component <= 2, "component must be 0 (x), 1 (y) or 2 (z)");
  require(std::isfinite(delta) && std::isfinite(vertical) && std::isfinite(angle),
          "amplitudes and angles must be finite");
  const double tol = 1e-12 * length;
  switch (kind) {
    case Kind::block:
    case Kind::ramp:
    case Kind::cosine:
    case Kind::half_sine:
      require(x_end > x_start, "a zone needs x_end > x_start (a width > 0)");
      require(x_start >= -tol && x_end <= length + tol, "the zone must lie inside the pipe");
      break;
    case Kind::step:
      require(x_start > 0.0 && x_start < length, "a step must be inside the pipe");
      break;
    case Kind::fault:
      require(width > 0.0, "a fault needs a width > 0");
      require(x_start - 0.5 * width >= -tol && x_start + 0.5 * width <= length + tol,
              "the fault zone must lie inside the pipe");
      break;
    case Kind::table: {
      require(table_x.size() >= 2 && table_factor.size() >= 2,
              "a table needs at least 2 chainages and 2 load factors");
      require(values.size() == table_x.size() * table_factor.size(),
              "a table needs one value per chainage and load factor");
      for (std::size_t i = 1; i < table_x.size(); ++i)
        require(table_x[i] > table_x[i - 1], "table chainages must increase strictly");
      for (std::size_t i = 1; i < table_factor.size(); ++i)
        require(table_factor[i] > table_factor[i - 1], "table load factors must increase strictly");
      require(table_x.front() >= -tol && table_x.back() <= length + tol,
              "table chainages must lie inside the pipe");
      for (double v : values) require(std::isfinite(v), "table values must be finite");
      break;
    }
  }  // switch (kind)
}

GroundMovement::GroundMovement(Kind kind, int component, double x_start, double x_end,
                               double delta) {
  GroundPattern p;
  p.kind = kind;
  p.component = component;
  p.x_start = x_start;
  p.x_end = x_end;
  p.delta = delta;
  patterns_.push_back(p);
}

GroundMovement::GroundMovement(std::vector<GroundPattern> patterns)
    : patterns_(std::move(patterns)) {}

std::array<double, 3> GroundMovement::at(double x, double factor) const {
  std::array<double, 3> g{0.0, 0.0, 0.0};
  for (const GroundPattern& p : patterns_) {
    const std::array<double, 3> d = p.at(x, factor);
    for (int c = 0; c < 3; ++c) g[c] += d[c];
  }
  return g;
}

void GroundMovement::validate(double length) const {
  for (std::size_t i = 0; i < patterns_.size(); ++i) {
    try {
      patterns_[i].validate(length);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("pattern " + std::to_string(i + 1) + ": " + e.what());
    }
  }
}

}  // namespace aspi::pipeline
