// Verify: the fitter recovers known parameters, from a closed form and from curves made by the
// interface model itself, and flags what the data cannot constrain.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "calibration/calibration_run.hpp"
#include "calibration/curve_fit.hpp"
#include "calibration/model_parameters.hpp"
#include "cases/model_file.hpp"
#include "drivers/direct_shear.hpp"
#include "interface/cns_interface_model.hpp"
#include "io/input_node.hpp"

namespace {

using namespace aspi;
using calibration::BoundedParameter;

std::vector<double> grid() {
  std::vector<double> x;
  for (int i = 1; i <= 40; ++i) x.push_back(0.1 * i);
  return x;
}

TEST(CurveFit, RecoversAnExponentialFromEveryStart) {
  // y = a (1 - exp(-x/b)): a = 2.5, b = 0.7.
  const std::vector<double> x = grid();
  auto fn = [&](const std::vector<double>& p) {
    std::vector<double> r;
    for (double xi : x)
      r.push_back(p[0] * (1 - std::exp(-xi / p[1])) - 2.5 * (1 - std::exp(-xi / 0.7)));
    return r;
  };
  calibration::FitOptions o;
  o.starts = 4;
  const auto f =
      calibration::fit_least_squares(fn, {{"a", 1.0, 0.1, 10.0}, {"b", 2.0, 0.01, 10.0}}, o);
  EXPECT_NEAR(f.x[0], 2.5, 1e-5);
  EXPECT_NEAR(f.x[1], 0.7, 1e-5);
  ASSERT_EQ(f.starts.size(), 4u);
  for (const auto& s : f.starts) {  // every start reaches the same optimum
    EXPECT_NEAR(s.x[0], 2.5, 1e-4) << s.status;
    EXPECT_NEAR(s.x[1], 0.7, 1e-4) << s.status;
  }
  EXPECT_TRUE(f.unconstrained.empty());
}

TEST(CurveFit, StaysInsideItsBounds) {
  // The unbounded optimum a = 2.5 lies above the upper bound 2: the fit ends just below it and
  // says it is pinned there.
  const std::vector<double> x = grid();
  auto fn = [&](const std::vector<double>& p) {
    std::vector<double> r;
    for (double xi : x) r.push_back(p[0] * xi - 2.5 * xi);
    return r;
  };
  const auto f = calibration::fit_least_squares(fn, {{"a", 1.0, 0.0, 2.0}}, {});
  EXPECT_LE(f.x[0], 2.0);
  EXPECT_GT(f.x[0], 1.99);
  ASSERT_EQ(f.unconstrained.size(), 1u);
  EXPECT_NE(f.unconstrained[0].find("upper bound"), std::string::npos);
}

TEST(CurveFit, FlagsParametersOnlyTheirProductInforms) {
  // y = a b x: only a b is identifiable.
  const std::vector<double> x = grid();
  auto fn = [&](const std::vector<double>& p) {
    std::vector<double> r;
    for (double xi : x) r.push_back(p[0] * p[1] * xi - 2.0 * xi + 0.01 * std::sin(7 * xi));
    return r;
  };
  const auto f = calibration::fit_least_squares(fn, {{"a", 1.5, 0.1, 10}, {"b", 1.5, 0.1, 10}}, {});
  EXPECT_NEAR(f.x[0] * f.x[1], 2.0, 1e-3);
  EXPECT_EQ(f.unconstrained.size(), 2u);
  EXPECT_LT(f.singular_values.back(), 1e-3 * f.singular_values.front());
  EXPECT_NEAR(std::abs(f.correlation[0][1]), 1.0, 1e-3);
}

TEST(CurveFit, HoldsAParameterWithoutEffectAndKeepsTheOthersStandardDeviations) {
  // y = a x, and b switches a term on only above 100, outside its bounds: b has no effect, J has
  // a direction of singular value 0, and a's standard deviation is the closed form of the linear
  // fit, sqrt(s^2 / sum x^2) with s^2 = sum r^2 / (n - 1).
  const std::vector<double> x = grid();
  auto fn = [&](const std::vector<double>& p) {
    std::vector<double> r;
    for (double xi : x)
      r.push_back(p[0] * xi - 2.0 * xi + 0.01 * std::sin(7 * xi) + (p[1] > 100 ? xi : 0.0));
    return r;
  };
  const auto f = calibration::fit_least_squares(fn, {{"a", 1.5, 0.1, 10}, {"b", 1.5, 0.1, 10}}, {});
  double sxx = 0.0, sxy = 0.0;
  for (double xi : x) {
    sxx += xi * xi;
    sxy += xi * (2.0 * xi - 0.01 * std::sin(7 * xi));
  }
  const double a = sxy / sxx;  // the linear least-squares slope
  double ss = 0.0;
  for (double xi : x) ss += std::pow(a * xi - 2.0 * xi + 0.01 * std::sin(7 * xi), 2);
  const double sd = std::sqrt(ss / (x.size() - 1) / sxx);
  EXPECT_NEAR(f.x[0], a, 1e-6);
  EXPECT_NEAR(f.std_dev[0], sd, 0.02 * sd);
  EXPECT_TRUE(std::isinf(f.std_dev[1]));
  EXPECT_LT(f.singular_values.back(), 1e-12 * f.singular_values.front());
  ASSERT_EQ(f.unconstrained.size(), 1u);
  EXPECT_EQ(f.unconstrained[0].rfind("b: no effect", 0), 0u) << f.unconstrained[0];
  EXPECT_EQ(f.correlation[0][1], 0.0);
}

/// Synthetic "DEM" curves: the interface model's own element tests with known constants.
std::vector<calibration::DemCurve> synthetic(const drivers::InterfaceDefinition& d,
                                             const calibration::VirtualTest& t) {
  const interface::CnsInterfaceModel model(d.parameters);
  drivers::DirectShearSetup setup;
  setup.sigma_n0 = t.sigma_n;
  setup.normal =
      t.cns ? interface::NormalCondition::cns(t.k_cns) : interface::NormalCondition::cnl();
  setup.protocol.monotonic_displacement = t.displacement;
  setup.du = 10e-6;
  calibration::DemCurve c;
  for (const auto& r : drivers::run_direct_shear(model, setup)) {
    dem::ShearRecord s;
    s.displacement = r.u;
    s.tau = r.tau;
    s.sigma_n = r.sigma_n;
    s.dilation = r.v;
    c.rows.push_back(s);
  }
  return {c};
}

TEST(CurveFit, RecoversInterfaceModelConstantsFromItsOwnCurves) {
  calibration::CalibrationSpec spec;
  spec.start = cases::read_interface_model(io::InputNode::load_file(
      std::string(ASPI_SOURCE_DIR) + "/models/interfaces/fujian_sand_rough.yaml"));
  spec.fit.points = 40;
  spec.fit.model_step = 10e-6;
  for (double s : {17e3, 50e3}) {
    calibration::VirtualTest t;
    t.name = "cnl_" + std::to_string(int(s / 1e3));
    t.sigma_n = s;
    t.displacement = 5e-3;
    spec.tests.push_back(t);
  }
  calibration::VirtualTest cns;
  cns.name = "cns_34";
  cns.sigma_n = 34e3;
  cns.cns = true;
  cns.k_cns = 50e6;
  cns.displacement = 5e-3;
  spec.tests.push_back(cns);
  // Truth: the rough model with other constants.
  drivers::InterfaceDefinition truth = spec.start;
  const std::vector<std::string> names = {"delta_cs", "k_t", "h_hat", "A_d", "n_b"};
  const std::vector<double> values = {36.0 * M_PI / 180.0, 400e6, 10.0, 0.7, 2.5};
  for (std::size_t j = 0; j < names.size(); ++j)
    calibration::set_parameter(truth, names[j], values[j]);
  std::vector<std::vector<calibration::DemCurve>> curves;
  for (const auto& t : spec.tests) curves.push_back(synthetic(truth, t));
  const auto tests = calibration::evaluate_tests(spec, curves, spec.start, spec.start);
  const std::vector<BoundedParameter> bounded = {{"delta_cs", 33.5 * M_PI / 180.0, 0.35, 0.87},
                                                 {"k_t", 200e6, 10e6, 5e9},
                                                 {"h_hat", 6.0, 0.2, 200.0},
                                                 {"A_d", 1.0, 0.02, 10.0},
                                                 {"n_b", 1.5, 0.05, 10.0}};
  auto fn = [&](const std::vector<double>& x) {
    drivers::InterfaceDefinition d = spec.start;
    for (std::size_t j = 0; j < x.size(); ++j) calibration::set_parameter(d, names[j], x[j]);
    return calibration::calibration_residuals(spec, tests, d);
  };
  calibration::FitOptions o;
  o.starts = 1;
  o.max_iterations = 80;
  const auto f = calibration::fit_least_squares(fn, bounded, o);
  for (std::size_t j = 0; j < names.size(); ++j) {
    std::printf("%-8s truth %.6g fitted %.6g +- %.2g\n", names[j].c_str(), values[j], f.x[j],
                f.std_dev[j]);
    EXPECT_NEAR(f.x[j] / values[j], 1.0, 0.01) << names[j];
  }
  EXPECT_LT(f.cost, 1e-8);
}

}  // namespace
