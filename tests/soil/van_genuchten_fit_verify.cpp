// Verification of soil/van_genuchten_fit.hpp on the thesis's (s, S_r) pairs (docs/theory.md section
// 1, 5).
#include "soil/van_genuchten_fit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace aspi::soil {
namespace {

// Mean suction and S_r "after" of the unsaturated pull-out tests (docs/theory.md section 10); the
// saturated test counts as (0, 1.0). The same pairs appear in the interface table of section 4.
const std::vector<std::pair<double, double>> kThesisPairs = {{0.0, 1.0},      {17.8e3, 0.833},
                                                             {17.3e3, 0.837}, {50.0e3, 0.745},
                                                             {48.0e3, 0.760}, {70.2e3, 0.692}};

double max_abs_residual(const VanGenuchten& c) {
  double worst = 0.0;
  for (const auto& [s, S_r] : kThesisPairs) {
    worst = std::max(worst, std::abs(c.degree_of_saturation(s) - S_r));
  }
  return worst;
}

TEST(VanGenuchtenFitVerify, QuotedThesisParametersMissTheData) {
  // a_vG = 0.07 1/kPa, n_vG = 0.11, m_vG = 0.7: S_r(17.8 kPa) = 0.610 instead of 0.833 and the
  // curve is almost flat (0.577 at 70.2 kPa), so it misses every unsaturated point by > 0.1.
  const VanGenuchten quoted{0.07e-3, 0.11, 0.7};
  EXPECT_NEAR(quoted.degree_of_saturation(17.8e3), 0.610, 1e-3);
  for (const auto& [s, S_r] : kThesisPairs) {
    if (s > 0.0) {
      EXPECT_GT(std::abs(quoted.degree_of_saturation(s) - S_r), 0.1) << "s = " << s;
    }
  }
}

TEST(VanGenuchtenFitVerify, MualemFitReproducesEachPoint) {
  const VanGenuchten c = fit_van_genuchten(kThesisPairs, true);
  // Result on this data: a = 1.554e-4 1/Pa (0.155 1/kPa), n = 1.1415, m = 0.1240;
  // residuals +0.004, +0.003, -0.005, -0.016, +0.016; rms 0.0097 over the six points.
  EXPECT_NEAR(c.a, 1.554e-4, 0.01e-4);
  EXPECT_NEAR(c.n, 1.1415, 1e-3);
  EXPECT_NEAR(c.m, 1.0 - 1.0 / c.n, 1e-14);
  EXPECT_LT(max_abs_residual(c), 0.02);
}

TEST(VanGenuchtenFitVerify, FreeFitReproducesEachPoint) {
  // Three free parameters on five informative points are not identifiable: the optimum runs to
  // the edge of the search box (a -> 0, m -> large, the stretched-exponential limit) and gains
  // little over the Mualem fit (max residual 0.013 against 0.016).
  const VanGenuchten c = fit_van_genuchten(kThesisPairs, false);
  EXPECT_LT(max_abs_residual(c), 0.02);
  EXPECT_LE(max_abs_residual(c), max_abs_residual(fit_van_genuchten(kThesisPairs, true)) + 1e-12);
}

}  // namespace
}  // namespace aspi::soil
