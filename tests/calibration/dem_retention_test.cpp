// Unit tests of the DEM degree-of-saturation points and the van Genuchten fit to them.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "calibration/dem_retention.hpp"
#include "core/errors.hpp"

namespace {

using namespace aspi;

// Points on a known Mualem curve (a 0.125 1/kPa, n 2.7) over the pendular range are fitted back.
TEST(DemRetention, FitRecoversAKnownCurve) {
  interface::RetentionCurve truth {
    0.125e-3, 2.7, 1.0 - 1.0 / 2.7
  };
  std::vector<calibration::SaturationPoint> pts;
  for (double s : {1000e3, 50e3, 200e3, 100e3, 500e3}) {  // unsorted on purpose
    const double S = truth.degree_of_saturation(s);
    pts.push_back({s, S, 0.8 * S, 1.2 * S});
  }
  const calibration::RetentionFit f = calibration::fit_retention(pts);
  EXPECT_NEAR(f.curve.a / truth.a, 1.0, 1e-3);
  EXPECT_NEAR(f.curve.n, truth.n, 1e-3);
  EXPECT_NEAR(f.curve.m, 1.0 - 1.0 / f.curve.n, 1e-12);
  EXPECT_LT(f.rms_log, 1e-4);
  EXPECT_DOUBLE_EQ(f.points.front().suction, 50e3);  // sorted by suction
  EXPECT_THROW(calibration::fit_retention({pts.front()}), std::invalid_argument);
}

// The points are the means over all rows of every seed at one suction; dry tests are skipped; a
// curve without a degree of saturation is an error naming its test.
TEST(DemRetention, PointsAreRowMeansPerSuction) {
  calibration::CalibrationSpec spec;
  spec.file = "spec.yaml";
  spec.tests.resize(3);
  spec.tests[0].name = "dry";
  spec.tests[1].name = "s100";
  spec.tests[1].suction = 100e3;
  spec.tests[2].name = "s100b";
  spec.tests[2].suction = 100e3;
  auto curve = [](std::vector<double> sr) {
    calibration::DemCurve c;
    c.label = "x seed 1";
    for (double v : sr) {
      dem::ShearRecord r;
      r.saturation = v;
      c.rows.push_back(r);
    }
    return c;
  };
  std::vector<std::vector<calibration::DemCurve>> curves = {
      {curve({0.0, 0.0})}, {curve({0.02, 0.01})}, {curve({0.03}), curve({0.01, 0.02, 0.03})}};
  const auto pts = calibration::dem_saturation(spec, curves);
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_DOUBLE_EQ(pts[0].suction, 100e3);
  EXPECT_NEAR(pts[0].S_r, 0.12 / 6.0, 1e-15);
  EXPECT_DOUBLE_EQ(pts[0].S_r_min, 0.01);
  EXPECT_DOUBLE_EQ(pts[0].S_r_max, 0.03);
  curves[1] = {curve({0.02, 0.0})};
  EXPECT_THROW(calibration::dem_saturation(spec, curves), core::InputError);
}

}  // namespace
