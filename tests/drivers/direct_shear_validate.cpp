// Validate: interface direct shear of the calibrated models against the lab data of the thesis
// (friction angles, dilation signs, the unsaturated peak-strength table).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "cases/model_file.hpp"
#include "drivers/clayey_sand_shear_table.hpp"
#include "drivers/direct_shear.hpp"
#include "interface/cns_interface_model.hpp"

namespace {

using namespace aspi;

constexpr double kDeg = M_PI / 180.0;

drivers::InterfaceDefinition load(const std::string& name) {
  return cases::read_interface_model(io::InputNode::load_file(
      std::string(ASPI_SOURCE_DIR) + "/models/interfaces/" + name + ".yaml"));
}

struct CnlResult {
  double peak_tau;  // Pa
  double end_tau;   // Pa, after 12 mm
  double v_max;     // m
  double v_end;     // m
};

CnlResult cnl(const drivers::InterfaceDefinition& d, double sigma_n, double suction = 0.0) {
  const interface::CnsInterfaceModel model(d.parameters);
  drivers::DirectShearSetup setup;
  setup.sigma_n0 = sigma_n;
  setup.external.suction = suction;
  setup.protocol.monotonic_displacement = 12e-3;
  setup.du = 10e-6;
  CnlResult r{0.0, 0.0, -1.0, 0.0};
  const auto h = drivers::run_direct_shear(model, setup);
  for (const auto& s : h) {
    r.peak_tau = std::max(r.peak_tau, s.tau);
    r.v_max = std::max(r.v_max, s.v);
  }
  r.end_tau = h.back().tau;
  r.v_end = h.back().v;
  return r;
}

// Lab interface friction angles (peak / critical) of docs/theory.md section 10, 17-100 kPa. The
// model matches the peak at 34 kPa by construction (n_b: auto); the other stresses and the critical
// angle are checks. Tolerance 1 degree, the resolution of the reported angles' scatter.
struct Surface {
  const char* model;
  double peak_deg, cs_deg;
};
const Surface kSurfaces[] = {{"fujian_sand_smooth", 18.4, 17.3},
                             {"fujian_sand_intermediate", 34.7, 29.4},
                             {"fujian_sand_rough", 37.9, 33.5},
                             {"fujian_sand_fbe", 19.2, 19.0},
                             {"fujian_sand_ea", 36.8, 33.8}};

TEST(DirectShearAgainstLab, FujianSandFrictionAnglesPerSurface) {
  for (const Surface& s : kSurfaces) {
    const auto d = load(s.model);
    for (double sigma : {17e3, 50e3, 100e3}) {
      const CnlResult r = cnl(d, sigma);
      EXPECT_NEAR(std::atan(r.peak_tau / sigma) / kDeg, s.peak_deg, 1.0) << s.model << " " << sigma;
      EXPECT_NEAR(std::atan(r.end_tau / sigma) / kDeg, s.cs_deg, 1.0) << s.model << " " << sigma;
    }
  }
}

TEST(DirectShearAgainstLab, RoughDilatesMoreThanSmoothAndSoftens) {
  const CnlResult rough = cnl(load("fujian_sand_rough"), 34e3);
  const CnlResult smooth = cnl(load("fujian_sand_smooth"), 34e3);
  const CnlResult fbe = cnl(load("fujian_sand_fbe"), 34e3);
  EXPECT_GT(rough.v_max, 1.5 * smooth.v_max);
  EXPECT_GT(rough.v_max, 1.5 * fbe.v_max);
  EXPECT_LT(rough.end_tau, 0.95 * rough.peak_tau);  // softening of the rough interface
}

TEST(DirectShearAgainstLab, ClayeySandDilationSigns) {
  const auto d = load("cdg_steel");
  // Saturated: slight dilation at 17 kPa, contraction at 100 kPa (docs/theory.md section 10).
  EXPECT_GT(cnl(d, 17e3).v_end, 0.0);
  EXPECT_LT(cnl(d, 100e3).v_end, 0.0);
  // At 50 kPa suction it dilates at every stress, by at most about 0.1 mm.
  for (double sigma : {17e3, 34e3, 50e3, 100e3}) {
    const CnlResult r = cnl(d, sigma, 50e3);
    EXPECT_GT(r.v_end, 0.0) << sigma;
    EXPECT_LT(r.v_max, 0.2e-3) << sigma;
  }
}

TEST(DirectShearAgainstLab, ClayeySandPeakStrengthTable) {
  // Peak interface shear strength against net normal stress 17/34/50/100 kPa and suction
  // 0/17.3/50/70.2 kPa: the thesis's 16 measured cells.
  const auto& table = drivers::clayey_sand_shear_table();
  ASSERT_EQ(table.size(), 16u);
  const auto d = load("cdg_steel");
  double sum2 = 0.0;
  for (const drivers::ClayeySandShearCell& c : table) {
    const double tau = cnl(d, c.sigma_n, c.suction).peak_tau / 1e3;
    const double measured = c.peak_tau / 1e3;
    EXPECT_NEAR(tau, measured, 8.0) << "s " << c.suction / 1e3 << " sigma " << c.sigma_n / 1e3;
    sum2 += (tau - measured) * (tau - measured);
  }
  const double rmse = std::sqrt(sum2 / 16.0);
  std::printf("clayey sand peak-strength RMSE %.2f kPa\n", rmse);
  EXPECT_LT(rmse, 5.0);  // stated tolerance: within the scatter of the 16 measured cells
}

}  // namespace
