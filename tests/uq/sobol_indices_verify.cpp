// Sobol indices of the Ishigami function against its closed-form first-order and total indices.
#include <gtest/gtest.h>

#include <cmath>

#include "uq/sampling_design.hpp"
#include "uq/sobol_indices.hpp"

namespace aspi::uq {
namespace {

// Ishigami & Homma (1990), a = 7, b = 0.1, x_i uniform on [-pi, pi].
double ishigami(double x1, double x2, double x3) {
  return std::sin(x1) + 7.0 * std::sin(x2) * std::sin(x2) + 0.1 * std::pow(x3, 4) * std::sin(x1);
}

TEST(SobolIndices, IshigamiWithinBootstrapIntervals) {
  const double a = 7.0, b = 0.1, pi4 = std::pow(M_PI, 4), pi8 = pi4 * pi4;
  // Closed form (Sobol' & Levitan 1999; Saltelli et al. 2010 section 4):
  const double V1 = 0.5 * std::pow(1 + b * pi4 / 5, 2), V2 = a * a / 8,
               V13 = b * b * pi8 * (1.0 / 18 - 1.0 / 50);
  const double V = V1 + V2 + V13;
  const double S[3] = {V1 / V, V2 / V, 0.0}, ST[3] = {(V1 + V13) / V, V2 / V, V13 / V};

  const std::size_t N = 20000, k = 3;
  const SamplingDesign design(SamplingMethod::monte_carlo, 1234, N, 2 * k);
  SobolDesignOutputs o;
  o.f_AB.assign(k, std::vector<double>(N));
  for (std::size_t j = 0; j < N; ++j) {
    double A[3], B[3];
    for (std::size_t i = 0; i < k; ++i) {
      A[i] = -M_PI + 2 * M_PI * design.uniform(j, i);
      B[i] = -M_PI + 2 * M_PI * design.uniform(j, k + i);
    }
    o.f_A.push_back(ishigami(A[0], A[1], A[2]));
    o.f_B.push_back(ishigami(B[0], B[1], B[2]));
    for (std::size_t i = 0; i < k; ++i) {
      double X[3] = {A[0], A[1], A[2]};
      X[i] = B[i];
      o.f_AB[i][j] = ishigami(X[0], X[1], X[2]);
    }
  }
  const auto s = sobol_indices(o, 500, 0.99, 77);
  for (std::size_t i = 0; i < k; ++i) {
    EXPECT_LE(s[i].first_low, S[i]) << "S_" << i + 1 << " " << s[i].first;
    EXPECT_GE(s[i].first_high, S[i]) << "S_" << i + 1 << " " << s[i].first;
    EXPECT_LE(s[i].total_low, ST[i]) << "S_T" << i + 1 << " " << s[i].total;
    EXPECT_GE(s[i].total_high, ST[i]) << "S_T" << i + 1 << " " << s[i].total;
    // The intervals are informative: under 0.06 wide at N = 20,000.
    EXPECT_LT(s[i].first_high - s[i].first_low, 0.06);
    EXPECT_LT(s[i].total_high - s[i].total_low, 0.06);
  }
}

TEST(SobolIndices, RejectsAConstantOutput) {
  SobolDesignOutputs o{{1, 1, 1}, {1, 1, 1}, {{1, 1, 1}}};
  EXPECT_THROW(sobol_indices(o, 10, 0.95, 1), std::invalid_argument);
}

}  // namespace
}  // namespace aspi::uq
