// Verification of soil/bishop.hpp: the thesis's Vanapalli interface fit (docs/theory.md section 1,
// 4).
#include "soil/bishop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "drivers/clayey_sand_shear_table.hpp"
#include "soil/soil_constants.hpp"

namespace aspi::soil {
namespace {

// Peak interface shear strength of clayey sand on steel (R_n 1.02), CNL, docs/theory.md section 10:
// the 16 measured cells (suction, S_r, net normal stress, peak tau).
const std::vector<drivers::ClayeySandShearCell>& table() {
  return drivers::clayey_sand_shear_table();
}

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
  ASSERT_EQ(table().size(), 16u);
  for (const drivers::ClayeySandShearCell& cell : table()) {
    const double r =
        tau_f(c, delta, 2.5, cell.degree_of_saturation, cell.suction, cell.sigma_n) - cell.peak_tau;
    sse += r * r;
    sum += cell.peak_tau;
    sum2 += cell.peak_tau * cell.peak_tau;
    worst_all = std::max(worst_all, std::abs(r));
    if (cell.sigma_n <= 34e3) {
      worst_low = std::max(worst_low, std::abs(r));
    }
  }
  const double sst = sum2 - sum * sum / 16.0;
  EXPECT_LT(worst_low, 3.6e3);
  EXPECT_LT(worst_all, 9.9e3);
  EXPECT_NEAR(std::sqrt(sse / 16.0), 5.01e3, 0.02e3);
  EXPECT_NEAR(1.0 - sse / sst, 0.926, 0.002);

  // The saturated row alone is reproduced within 3.2 kPa (chi plays no part there).
  for (const drivers::ClayeySandShearCell& cell : table()) {
    if (cell.suction != 0.0) continue;
    EXPECT_NEAR(tau_f(c, delta, 2.5, 1.0, 0.0, cell.sigma_n), cell.peak_tau, 3.2e3);
  }
}

TEST(BishopVerify, JointFitReproducesTableWithinSevenKpa) {
  // The joint least-squares set above (c' 7.664 kPa, delta' 28.883 deg, kappa_int 2.5) keeps every
  // cell within 6.9 kPa (worst +6.85 kPa, saturated at 100 kPa), RMSE 2.95 kPa.
  double worst = 0.0;
  for (const drivers::ClayeySandShearCell& cell : table()) {
    worst = std::max(worst, std::abs(tau_f(7.664e3, 28.883 * deg, 2.5, cell.degree_of_saturation,
                                           cell.suction, cell.sigma_n) -
                                     cell.peak_tau));
  }
  EXPECT_LT(worst, 6.9e3);
}

}  // namespace
}  // namespace aspi::soil
