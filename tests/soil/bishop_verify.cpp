// Verification of soil/bishop.hpp: the thesis's Vanapalli interface fit (docs/theory.md section 1,
// 4).
#include "soil/bishop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "soil/soil_constants.hpp"

namespace aspi::soil {
namespace {

// Peak interface shear strength of clayey sand on steel (R_n 1.02), CNL, docs/theory.md section 10.
struct Row {
  double S_r;     // [-]
  double s;       // [Pa]
  double tau[4];  // [Pa] at the net normal stresses below
};
constexpr double kSigmaNet[4] = {17e3, 34e3, 50e3, 100e3};
constexpr Row kTable[4] = {
    {1.000, 0.0, {17.12e3, 26.24e3, 37.08e3, 55.98e3}},
    {0.833, 17.3e3, {25.95e3, 32.62e3, 46.60e3, 70.46e3}},
    {0.745, 50.0e3, {27.35e3, 37.52e3, 50.33e3, 75.97e3}},
    {0.692, 70.2e3, {28.07e3, 40.14e3, 53.72e3, 79.73e3}},
};

double tau_f(double c, double delta, double kappa, double S_r, double s, double sigma_net) {
  return c + bishop_stress(sigma_net, s, chi_from_saturation(S_r, kappa)) * std::tan(delta);
}

TEST(BishopVerify, VanapalliInterfaceFitOfTheThesis) {
  // tau_f = c' + (sigma_net + S_r^2.5*s)*tan(24.8 deg), c' = 10.8 kPa. Hand check of one cell:
  // S_r 0.692, s 70.2 kPa, sigma 17 kPa: chi = 0.692^2.5 = 0.3984, chi*s = 27.97 kPa,
  // tau = 10.8 + 44.97*0.46206 = 31.58 kPa (table 28.07).
  const double c = 10.8e3;
  const double delta = 24.8 * deg;
  EXPECT_NEAR(tau_f(c, delta, 2.5, 0.692, 70.2e3, 17e3), 31.58e3, 0.02e3);

  // Finding: the quoted set matches the table within 3.6 kPa at 17 and 34 kPa, but falls 5-10 kPa
  // below the unsaturated strengths at 50 and 100 kPa (worst -9.8 kPa at S_r 0.692, 100 kPa);
  // RMSE 5.0 kPa and R^2 0.93 over the 16 cells, not the quoted 0.99. c' 10.8 and delta' 24.8 are
  // the saturated row alone (its own regression gives 10.84 kPa and 24.84 deg); the suction rows
  // have steeper envelopes (28.7-31.6 deg), which a constant delta' cannot follow. A joint
  // three-parameter fit gives c' 7.7 kPa, delta' 28.9 deg, kappa_int 2.5-2.65 (R^2 0.974).
  double sse = 0.0;
  double sum = 0.0;
  double sum2 = 0.0;
  double worst_low = 0.0;
  double worst_all = 0.0;
  for (const Row& row : kTable) {
    for (int j = 0; j < 4; ++j) {
      const double r = tau_f(c, delta, 2.5, row.S_r, row.s, kSigmaNet[j]) - row.tau[j];
      sse += r * r;
      sum += row.tau[j];
      sum2 += row.tau[j] * row.tau[j];
      worst_all = std::max(worst_all, std::abs(r));
      if (kSigmaNet[j] <= 34e3) {
        worst_low = std::max(worst_low, std::abs(r));
      }
    }
  }
  const double sst = sum2 - sum * sum / 16.0;
  EXPECT_LT(worst_low, 3.6e3);
  EXPECT_LT(worst_all, 9.9e3);
  EXPECT_NEAR(std::sqrt(sse / 16.0), 5.01e3, 0.02e3);
  EXPECT_NEAR(1.0 - sse / sst, 0.926, 0.002);

  // The saturated row alone is reproduced within 3.2 kPa (chi plays no part there).
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(tau_f(c, delta, 2.5, 1.0, 0.0, kSigmaNet[j]), kTable[0].tau[j], 3.2e3);
  }
}

TEST(BishopVerify, JointFitReproducesTableWithinSevenKpa) {
  // The joint least-squares set above (c' 7.664 kPa, delta' 28.883 deg, kappa_int 2.5) keeps every
  // cell within 6.9 kPa (worst +6.85 kPa, saturated at 100 kPa), RMSE 2.95 kPa.
  double worst = 0.0;
  for (const Row& row : kTable) {
    for (int j = 0; j < 4; ++j) {
      worst = std::max(
          worst,
          std::abs(tau_f(7.664e3, 28.883 * deg, 2.5, row.S_r, row.s, kSigmaNet[j]) - row.tau[j]));
    }
  }
  EXPECT_LT(worst, 6.9e3);
}

}  // namespace
}  // namespace aspi::soil
