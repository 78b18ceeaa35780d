// Ranges of input values: the reference's text read into SI bounds, and bounds written back.
#include "io/value_range.hpp"

#include <cmath>
#include <stdexcept>

#include "core/quantity.hpp"

namespace aspi::io {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

/// One bound, `text` a number with or without its unit; `fallback` the unit when it has none.
double bound_of(const std::string& text, const std::string& fallback,
                const core::Dimension& dimension, const std::string& range) {
  const core::QuantityText q = core::split_quantity(text);
  const std::string unit = q.unit.empty() ? fallback : q.unit;
  if (unit.empty()) {
    if (dimension != core::dim::dimensionless && q.number != 0.0)
      throw std::invalid_argument("range '" + range + "': bound '" + text + "' of a " +
                                  dimension.to_string() + " needs a unit");
    return q.number;
  }
  try {
    return core::parse_quantity(q.unit.empty() ? text + " " + unit : text, dimension);
  } catch (const core::QuantityError& e) {
    throw std::invalid_argument("range '" + range + "': " + e.what());
  }
}

}  // namespace

bool ValueRange::contains(double value) const {
  const bool above = lo_inclusive ? value >= lo : value > lo;
  const bool below = hi_inclusive ? value <= hi : value < hi;
  return above && below;
}

ValueRange parse_range(const std::string& text, const core::Dimension& dimension) {
  const std::string t = trim(text);
  ValueRange r;
  for (const char* op : {">=", "<=", ">", "<"}) {
    const std::string o = op;
    if (t.compare(0, o.size(), o) != 0) continue;
    const double v = bound_of(trim(t.substr(o.size())), "", dimension, text);
    if (o[0] == '>') {
      r.lo = v;
      r.lo_inclusive = o.size() == 2;
    } else {
      r.hi = v;
      r.hi_inclusive = o.size() == 2;
    }
    return r;
  }
  const std::string bad = "range '" + text + "': expected 'in [lo, hi]' or '>= lo' style text";
  if (t.compare(0, 3, "in ") != 0) throw std::invalid_argument(bad);
  const std::string body = trim(t.substr(3));
  const std::size_t close = body.find_last_of("])");
  const std::size_t comma = body.find(',');
  if (body.empty() || (body[0] != '[' && body[0] != '(') || close == std::string::npos ||
      comma == std::string::npos || comma > close)
    throw std::invalid_argument(bad);
  const std::string after = trim(body.substr(close + 1));
  const std::string lo_text = trim(body.substr(1, comma - 1));
  const std::string hi_text = trim(body.substr(comma + 1, close - comma - 1));
  // A bound without a unit takes the unit after the bracket, else the other bound's.
  const auto unit_of = [](const std::string& s) { return core::split_quantity(s).unit; };
  const std::string lo_unit = after.empty() ? unit_of(hi_text) : after;
  const std::string hi_unit = after.empty() ? unit_of(lo_text) : after;
  r.lo = bound_of(lo_text, lo_unit, dimension, text);
  r.hi = bound_of(hi_text, hi_unit, dimension, text);
  r.lo_inclusive = body[0] == '[';
  r.hi_inclusive = body[close] == ']';
  if (!(r.lo < r.hi)) throw std::invalid_argument("range '" + text + "' is empty");
  return r;
}

std::string describe_bounds(double lo, double hi, bool lo_inclusive, bool hi_inclusive,
                            const std::string& unit) {
  const std::string suffix = unit.empty() ? "" : " " + unit;
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    return std::string("in ") + (lo_inclusive ? "[" : "(") + core::format_number(lo) + ", " +
           core::format_number(hi) + (hi_inclusive ? "]" : ")") + suffix;
  }
  if (has_lo) {
    return (lo_inclusive ? ">= " : "> ") + core::format_number(lo) + suffix;
  }
  if (has_hi) {
    return (hi_inclusive ? "<= " : "< ") + core::format_number(hi) + suffix;
  }
  return "finite";
}

}  // namespace aspi::io
