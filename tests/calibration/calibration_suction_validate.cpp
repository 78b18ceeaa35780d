// Validate: the model calibrated on the pendular DEM suction matrix follows the DEM's strength
// against suction. Uses stored DEM curves only; never runs the DEM.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "calibration/calibration_run.hpp"
#include "calibration/dem_test_store.hpp"
#include "calibration/shear_curve.hpp"
#include "cases/calibration_spec_reader.hpp"
#include "cases/model_file.hpp"
#include "io/input_node.hpp"

namespace {

using namespace aspi;
namespace fs = std::filesystem;

const fs::path kRoot(ASPI_SOURCE_DIR);
const fs::path kStore = kRoot / "dem_reference" / "results" / "calibration";

/// One suction level of the matrix: DEM (mean curve of the seeds, and each seed's own peak) and
/// the calibrated model.
struct Level {
  std::string name;
  double suction = 0.0;                           ///< [Pa]
  double dem_peak = 0.0;                          ///< peak tau of the seeds' mean curve [Pa]
  double dem_critical = 0.0;                      ///< last-fifth mean tau of it [Pa]
  double dem_peak_standard_error = 0.0;           ///< of the mean of the seeds' own peaks [Pa]
  double model_peak = 0.0, model_critical = 0.0;  ///< [Pa]
};

/// The calibration of cases/calibration/dem_rough_pendular.yaml, run once per binary on the
/// stored curves (the fit of five parameters on six mean curves takes seconds).
struct Pendular {
  calibration::CalibrationSpec spec;
  calibration::CalibrationResult result;
  std::vector<Level> levels;  ///< by increasing suction
};

const Pendular& pendular() {
  static const Pendular p = [] {
    Pendular c;
    c.spec = cases::read_calibration_spec(
        kRoot / "cases" / "calibration" / "dem_rough_pendular.yaml", kStore);
    const calibration::DemTestStore store(c.spec.store, "test");
    c.result = calibration::run_calibration(c.spec, store, /*run_missing=*/false, 1, nullptr);
    for (const calibration::TestOutcome& t : c.result.tests) {
      Level l;
      l.name = t.test.name;
      l.suction = t.test.suction;
      l.dem_peak = t.dem_metrics.peak_tau;
      l.dem_critical = t.dem_metrics.critical_tau;
      l.model_peak = t.fitted_metrics.peak_tau;
      l.model_critical = t.fitted_metrics.critical_tau;
      std::vector<double> peaks;
      for (const calibration::DemCurve& d : t.dem)
        peaks.push_back(
            calibration::curve_metrics(calibration::dem_mean_curve({d}, t.test, c.spec.fit.points,
                                                                   c.spec.dem.length_scale))
                .peak_tau);
      double mean = 0.0, ss = 0.0;
      for (double x : peaks) mean += x / peaks.size();
      for (double x : peaks) ss += (x - mean) * (x - mean);
      const double n = static_cast<double>(peaks.size());
      l.dem_peak_standard_error = n > 1 ? std::sqrt(ss / (n - 1) / n) : 0.0;
      c.levels.push_back(l);
    }
    std::sort(c.levels.begin(), c.levels.end(),
              [](const Level& a, const Level& b) { return a.suction < b.suction; });
    return c;
  }();
  return p;
}

double rel(double model, double dem) { return (model - dem) / dem; }

// The model's retention curve is the DEM's own degree of saturation: within 25 % of the DEM's
// mean S_r at every suction. 25 %: within one DEM test S_r itself falls by 35-45 % from the end of
// consolidation to the end of shearing (bridges rupture in the dilating band), so the mean is
// representative to about a quarter.
TEST(CalibrationPendularDem, RetentionCurveFollowsTheDemSaturation) {
  const Pendular& p = pendular();
  ASSERT_GE(p.result.retention.points.size(), 2u);
  for (const auto& q : p.result.retention.points) {
    const double model = p.result.fitted.parameters.swrc.degree_of_saturation(q.suction);
    std::printf("s %.0f kPa: S_r model %.5f, DEM %.5f (rows %.5f-%.5f)\n", q.suction * 1e-3, model,
                q.S_r, q.S_r_min, q.S_r_max);
    EXPECT_LT(std::abs(rel(model, q.S_r)), 0.25) << q.suction;
  }
}

/// Prints every pair of levels (i < j) in `range` and checks it: where the DEM's change of peak
/// strength is resolved (larger than twice the standard error of the difference of the two seed
/// means), the model changes in the same direction; between neighbouring levels where it is not
/// resolved, the model's change stays within the 10 % of the level that the per-level check
/// allows (it must not invent a trend the DEM does not show).
void expect_same_trend(const std::vector<Level>& levels, std::size_t from, std::size_t to,
                       bool pairs_with_first_only) {
  for (std::size_t i = from; i + 1 < to; ++i) {
    for (std::size_t j = i + 1; j < to; ++j) {
      const Level& a = levels[i];
      const Level& b = levels[j];
      const double d_dem = b.dem_peak - a.dem_peak;
      const double d_model = b.model_peak - a.model_peak;
      const double noise = 2.0 * std::hypot(a.dem_peak_standard_error, b.dem_peak_standard_error);
      const bool resolved = std::abs(d_dem) > noise;
      std::printf("%5.0f -> %5.0f kPa: DEM %+6.2f kPa (noise %.2f, %s), model %+6.2f kPa\n",
                  a.suction * 1e-3, b.suction * 1e-3, d_dem * 1e-3, noise * 1e-3,
                  resolved ? "resolved" : "not resolved", d_model * 1e-3);
      if (resolved)
        EXPECT_GT(d_model * d_dem, 0.0) << a.name << " -> " << b.name << ": sign of the change";
      else if (j == i + 1)
        EXPECT_LT(std::abs(d_model), 0.10 * std::max(a.dem_peak, b.dem_peak))
            << a.name << " -> " << b.name << ": a change the DEM does not resolve";
    }
    if (pairs_with_first_only) break;
  }
}

// Bridges raise the peak strength: from dry to every pendular level the DEM's rise is resolved
// (+12 to +18 kPa on 38 kPa, against 0.5-3.5 kPa of seed noise) and the model must rise too.
TEST(CalibrationPendularDem, PeakStrengthRisesFromDryIntoThePendularRegime) {
  const Pendular& p = pendular();
  ASSERT_GE(p.levels.size(), 3u);
  ASSERT_EQ(p.levels.front().suction, 0.0);
  expect_same_trend(p.levels, 0, p.levels.size(), /*pairs_with_first_only=*/true);
}

// In the pendular regime the model follows the DEM's trend of strength against
// suction, including its fall at high suction; and it reproduces the DEM curves' peak and
// critical (last-fifth mean) shear stress within 10 % (the calibration's tolerance, as for the dry
// curves in calibration_validate.cpp) at every suction level.
//
// The DEM's peak falls from 55.95 kPa at 50 kPa suction to 50.01 kPa at 1000 kPa (resolved
// against 3.5 kPa of seed noise) while its critical strength rises from 35.4 to 38.9 kPa: its
// curves grow lower, broader and longer-dilating as the bridges shrink (S_r 4 % to 0.024 %).
// The Bishop shift S_r^kappa_int s alone cannot do this (one term for peak and critical; the
// fit gave a flat peak of 58 kPa, +17 % at 1000 kPa). The model's pendular bridges do
// (CnsInterfaceParameters c_s, h_b, t_b): a capillary cohesion that stays as chi_int s fades, a
// stiffer hardening, and a band that thickens as S_r^(-t_b). Fitted (2026-12-18): kappa_int 0.70,
// de_Gamma_s 0.025, c_s 3.0 kPa, h_b 1.52, t_b 0.082; model peak 55.8 falling to 53.0 kPa (the
// DEM's fall is 5.9 kPa, the model's 2.8), every level within 10 % (worst: the dry critical,
// +9.9 %, which is the start model's; of the wet levels the peak at 1000 kPa, +6.0 %).
TEST(CalibrationPendularDem, FollowsTheDemInThePendularRegime) {
  const Pendular& p = pendular();
  for (const Level& l : p.levels) {
    std::printf(
        "s %6.0f kPa: peak %.2f vs DEM %.2f +- %.2f kPa (%+.1f %%), critical %.2f vs %.2f kPa "
        "(%+.1f %%)\n",
        l.suction * 1e-3, l.model_peak * 1e-3, l.dem_peak * 1e-3, l.dem_peak_standard_error * 1e-3,
        100 * rel(l.model_peak, l.dem_peak), l.model_critical * 1e-3, l.dem_critical * 1e-3,
        100 * rel(l.model_critical, l.dem_critical));
    EXPECT_LT(std::abs(rel(l.model_peak, l.dem_peak)), 0.10) << l.name << ": peak";
    EXPECT_LT(std::abs(rel(l.model_critical, l.dem_critical)), 0.10) << l.name << ": critical";
  }
  ASSERT_GE(p.levels.size(), 3u);
  expect_same_trend(p.levels, 1, p.levels.size(), /*pairs_with_first_only=*/false);
}

// The committed model (models/interfaces/fujian_sand_rough_dem_pendular.yaml, the spec's
// model_out) is this fit: its pendular constants are the fitted ones and it gives the same peak
// and critical strength at every level within 0.1 % (the file keeps six digits), and its
// provenance names every DEM curve it was fitted to.
TEST(CalibrationPendularDem, CommittedModelIsTheFit) {
  const Pendular& p = pendular();
  const drivers::InterfaceDefinition model =
      cases::read_interface_model(io::InputNode::load_file(p.spec.model_out));
  const interface::CnsInterfaceParameters& a = model.parameters;
  const interface::CnsInterfaceParameters& b = p.result.fitted.parameters;
  for (const auto& [x, y] : {std::pair{a.kappa_int, b.kappa_int},
                             {a.de_Gamma_s, b.de_Gamma_s},
                             {a.c_s, b.c_s},
                             {a.h_b, b.h_b},
                             {a.t_b, b.t_b},
                             {a.swrc.a, b.swrc.a},
                             {a.swrc.n, b.swrc.n}})
    EXPECT_NEAR(x, y, 1e-5 * std::abs(y));
  const calibration::DemTestStore store(p.spec.store, "test");
  const auto curves = calibration::dem_curves(p.spec, store, /*run_missing=*/false, 1, nullptr);
  const auto tests = calibration::evaluate_tests(p.spec, curves, p.spec.start, model);
  ASSERT_EQ(tests.size(), p.result.tests.size());
  for (std::size_t i = 0; i < tests.size(); ++i) {
    const auto& m = tests[i].fitted_metrics;
    const auto& f = p.result.tests[i].fitted_metrics;
    EXPECT_NEAR(m.peak_tau, f.peak_tau, 1e-3 * f.peak_tau) << tests[i].test.name;
    EXPECT_NEAR(m.critical_tau, f.critical_tau, 1e-3 * f.critical_tau) << tests[i].test.name;
  }
  const std::string provenance = io::InputNode::load_file(p.spec.model_out).text("provenance");
  for (const auto& t : p.result.tests)
    for (const auto& d : t.dem) EXPECT_NE(provenance.find(d.hash), std::string::npos) << d.label;
}

}  // namespace
