// The DEM's degree of saturation against suction, and the van Genuchten curve fitted to it.
#include "calibration/dem_retention.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "calibration/curve_fit.hpp"
#include "core/errors.hpp"

namespace aspi::calibration {

std::vector<SaturationPoint> dem_saturation(const CalibrationSpec& spec,
                                            const std::vector<std::vector<DemCurve>>& curves) {
  struct Sum {
    double total = 0.0, lo = 1e300, hi = 0.0;
    long n = 0;
  };
  std::map<double, Sum> by_suction;
  for (std::size_t t = 0; t < spec.tests.size(); ++t) {
    const VirtualTest& v = spec.tests[t];
    if (!(v.suction > 0.0)) continue;
    Sum& s = by_suction[v.suction];
    for (const DemCurve& c : curves.at(t))
      for (const dem::ShearRecord& r : c.rows) {
        if (!(r.saturation > 0.0))
          throw core::InputError({spec.file.string(), 0, 0}, "tests",
                                 "DEM " + c.label + " (" + c.hash +
                                     ") has no degree of saturation (no bridge, or stored "
                                     "without the column): fit.retention: dem cannot use it");
        s.total += r.saturation;
        s.lo = std::min(s.lo, r.saturation);
        s.hi = std::max(s.hi, r.saturation);
        ++s.n;
      }
  }
  std::vector<SaturationPoint> out;
  for (const auto& [suction, s] : by_suction)
    if (s.n > 0) out.push_back({suction, s.total / static_cast<double>(s.n), s.lo, s.hi});
  return out;
}

RetentionFit fit_retention(const std::vector<SaturationPoint>& points) {
  if (points.size() < 2) throw std::invalid_argument("fit_retention: need two or more points");
  RetentionFit f;
  f.points = points;
  std::sort(
      f.points.begin(), f.points.end(),
      [](const SaturationPoint& a, const SaturationPoint& b) { return a.suction < b.suction; });
  auto curve_of = [](const std::vector<double>& x) {
    interface::RetentionCurve c;
    c.a = x[0];
    c.n = x[1];
    c.m = 1.0 - 1.0 / x[1];
    return c;
  };
  const ResidualFunction residuals = [&](const std::vector<double>& x) {
    const interface::RetentionCurve c = curve_of(x);
    std::vector<double> r;
    for (const SaturationPoint& p : f.points)
      r.push_back(std::log(c.degree_of_saturation(p.suction) / p.S_r));
    return r;
  };
  // Start from the power-law tail S_r ~ (a s)^-(n - 1) through the end points.
  const SaturationPoint& lo = f.points.front();
  const SaturationPoint& hi = f.points.back();
  const double slope = std::log(hi.S_r / lo.S_r) / std::log(hi.suction / lo.suction);
  const double n0 = std::clamp(1.0 - slope, 1.1, 9.0);
  const double s_mid = std::sqrt(lo.suction * hi.suction);
  const double S_mid = std::sqrt(lo.S_r * hi.S_r);
  const double a0 = std::clamp(std::pow(S_mid, -1.0 / (n0 - 1.0)) / s_mid, 2e-9, 5e-2);
  const std::vector<BoundedParameter> params = {{"a", a0, 1e-9, 1e-1}, {"n", n0, 1.02, 10.0}};
  FitOptions o;
  o.starts = 3;
  o.max_iterations = 200;
  const FitResult r = fit_least_squares(residuals, params, o);
  f.curve = curve_of(r.x);
  double ss = 0.0;
  for (const SaturationPoint& p : f.points) {
    const double model = f.curve.degree_of_saturation(p.suction);
    ss += std::pow(std::log(model / p.S_r), 2);
    f.max_relative = std::max(f.max_relative, std::abs(model / p.S_r - 1.0));
  }
  f.rms_log = std::sqrt(ss / static_cast<double>(f.points.size()));
  return f;
}

}  // namespace aspi::calibration
