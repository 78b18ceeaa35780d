// Unit table and parser of the DEM case files' quantities (docs/design.md "Formats").
#include "dem/quantity.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace aspi::dem {

namespace {

struct Unit {
  const char* name;
  Dimension dim;
  double factor;  // SI value of one unit
};

const std::vector<Unit>& units() {
  static const std::vector<Unit> table = {
      {"m", Dimension::length, 1.0},
      {"cm", Dimension::length, 1e-2},
      {"mm", Dimension::length, 1e-3},
      {"um", Dimension::length, 1e-6},
      {"Pa", Dimension::stress, 1.0},
      {"kPa", Dimension::stress, 1e3},
      {"MPa", Dimension::stress, 1e6},
      {"GPa", Dimension::stress, 1e9},
      {"kg/m^3", Dimension::density, 1.0},
      {"g/cm^3", Dimension::density, 1e3},
      {"m/s", Dimension::velocity, 1.0},
      {"mm/s", Dimension::velocity, 1e-3},
      {"m/s^2", Dimension::acceleration, 1.0},
      {"s", Dimension::time, 1.0},
      {"ms", Dimension::time, 1e-3},
      {"rad", Dimension::angle, 1.0},
      {"deg", Dimension::angle, M_PI / 180.0},
      {"N/m", Dimension::surface_tension, 1.0},
      {"mN/m", Dimension::surface_tension, 1e-3},
      {"m^3", Dimension::volume, 1.0},
      {"mm^3", Dimension::volume, 1e-9},
      {"Pa/m", Dimension::stress_gradient, 1.0},
      {"kPa/mm", Dimension::stress_gradient, 1e6},
      {"MPa/m", Dimension::stress_gradient, 1e6},
      {"kPa/m", Dimension::stress_gradient, 1e3},
      {"N/m^3", Dimension::stress_gradient, 1.0},
      {"kN/m^3", Dimension::stress_gradient, 1e3},
  };
  return table;
}

std::string units_of(Dimension d) {
  std::string s;
  for (const auto& u : units())
    if (u.dim == d) s += (s.empty() ? "" : ", ") + std::string(u.name);
  return s;
}

}  // namespace

std::string dimension_name(Dimension d) {
  switch (d) {
    case Dimension::length:
      return "length [m]";
    case Dimension::stress:
      return "stress [Pa]";
    case Dimension::density:
      return "density [kg/m^3]";
    case Dimension::velocity:
      return "velocity [m/s]";
    case Dimension::acceleration:
      return "acceleration [m/s^2]";
    case Dimension::time:
      return "time [s]";
    case Dimension::angle:
      return "angle [rad]";
    case Dimension::surface_tension:
      return "surface tension [N/m]";
    case Dimension::volume:
      return "volume [m^3]";
    case Dimension::stress_gradient:
      return "stress per length [Pa/m]";
  }
  return "?";
}

double parse_quantity(const std::string& text, Dimension expected) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (end == begin || !std::isfinite(value))
    throw std::invalid_argument("'" + text + "' is not a number with a unit (expected a " +
                                dimension_name(expected) + ", e.g. in " + units_of(expected) + ")");
  std::string unit(end);
  const auto first = unit.find_first_not_of(" \t");
  if (first == std::string::npos)
    throw std::invalid_argument("bare number '" + text + "' needs a unit: expected a " +
                                dimension_name(expected) + " in " + units_of(expected));
  unit = unit.substr(first, unit.find_last_not_of(" \t") - first + 1);
  for (const auto& u : units()) {
    if (unit != u.name) continue;
    if (u.dim != expected)
      throw std::invalid_argument("unit '" + unit + "' is a " + dimension_name(u.dim) +
                                  ", expected a " + dimension_name(expected));
    return value * u.factor;
  }
  throw std::invalid_argument("unknown unit '" + unit + "' (expected a " +
                              dimension_name(expected) + " in " + units_of(expected) + ")");
}

}  // namespace aspi::dem
