// Verify: the validation baselines (report/guideline_baselines.hpp) against hand-written closed
// forms.
#include "report/guideline_baselines.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace aspi::report {
namespace {

const std::string kCases = std::string(ASPI_SOURCE_DIR) + "/cases/thesis/";
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// Rough-34 written out from the thesis sections 2-4: D 102 mm, sigma_c' 34 kPa, phi' 39.6 deg,
// K0 = 1 - sin(phi'), e_0 at I_D 0.85, Oztoprak-Bolton A 126, m 1, Bolton psi_max, f_R at the
// rough bound R_n 0.5, u_c 2.85 mm, dgamma of a 4 mm steel wall against 17 kN/m^3 sand.
TEST(GuidelineBaselines, ThesisDryClosedFormOfRough34) {
  const cases::CaseDefinition c = cases::read_case_file(kCases + "pullout_rough_34.yaml");
  const double D = 0.102, sigma_c = 34.0, phi = 39.6 * kDeg;  // kPa inside the Bolton logs
  const double K0 = 1.0 - std::sin(phi);
  const double sigma_i = 0.5 * (1.0 + K0) * sigma_c;
  const double e0 = 0.797 - 0.85 * (0.797 - 0.526);
  const double G = 126.0 * 100.0 / std::pow(1.0 + e0, 3) * (sigma_i / 100.0);  // kPa
  const double I_R = 0.85 * (7.1 + 0.75 * std::log(sigma_i) - std::log(sigma_i)) - 1.0;
  const double psi = 3.8 / 0.62 * I_R * kDeg;
  EXPECT_NEAR(psi / kDeg, 26.8, 0.05);  // the thesis's worked check
  const double W = kPi * (D * D - 0.094 * 0.094) / 4.0 * 7930.0 * 9.81;  // N/m
  const double dgamma = (W / (kPi * D * D / 4.0) - 17.0e3) / 1e3;        // kN/m^3
  const double f_R = 1.13 + 0.20 * std::log(0.5);
  const double sigma_n = sigma_i + 2.0 * G * (2.85 / 102.0) * std::tan(psi) + D / 4.0 * dgamma;
  const double T = kPi * D * sigma_n * std::tan(f_R * phi);  // kN/m
  EXPECT_NEAR(thesis_baseline_T(c) / 1e3, T, 1e-9 * T);
  EXPECT_NEAR(T, 11.63, 0.01);
}

TEST(GuidelineBaselines, Ala2001OfRough34AndFbe34) {
  const double D = 0.102, sigma_c = 34.0, phi = 39.6 * kDeg;
  const double K0 = 1.0 - std::sin(phi);
  const auto ala = [&](double f) {
    return kPi * D * 0.5 * (1.0 + K0) * sigma_c * std::tan(f * phi);
  };
  const auto rough = cases::read_case_file(kCases + "pullout_rough_34.yaml");
  const auto fbe = cases::read_case_file(kCases + "pullout_fbe_34.yaml");
  const auto smooth = cases::read_case_file(kCases + "pullout_smooth_34.yaml");
  EXPECT_NEAR(ala2001_baseline_T(rough) / 1e3, ala(0.8), 1e-9);
  EXPECT_NEAR(ala2001_baseline_T(fbe) / 1e3, ala(0.6), 1e-9);
  EXPECT_NEAR(ala2001_baseline_T(smooth) / 1e3, ala(0.7), 1e-9);
  EXPECT_FALSE(in_unsaturated_set(rough));
}

// P17W14 with Eq. 6-4: the case's u_c 0.74 mm, psi_max 5.71 deg, dgamma 1.10 kN/m^3 and S_r
// 0.692; the thesis's own c_int' 10.8 kPa, delta' 24.8 deg and kappa_int 2.5 (docs/theory.md
// section 10); G_u = 6.113 MPa/(1 + e)^3 (sigma' in kPa)^0.448 with chi = S_r^2
// (models/soils/cdg_clayey_sand).
TEST(GuidelineBaselines, ThesisUnsaturatedClosedFormOfP17W14) {
  const cases::CaseDefinition c = cases::read_case_file(kCases + "unsat_P17W14.yaml");
  ASSERT_TRUE(in_unsaturated_set(c));
  const double D = 0.102, sigma_c = 17.0, s = 70.2, S_r = 0.692;
  const double K0 = 1.0 - std::sin(38.0 * kDeg);
  const double sigma_0 = 0.5 * (1.0 + K0) * sigma_c;
  const double G_u = 6.113e3 / std::pow(1.538, 3) * std::pow(sigma_0 + S_r * S_r * s, 0.448);
  const double sigma_n = sigma_0 + std::pow(S_r, 2.5) * s +
                         2.0 * G_u * (0.74 / 102.0) * std::tan(5.71 * kDeg) + D / 4.0 * 1.10;
  const double T = kPi * D * (10.8 + sigma_n * std::tan(24.8 * kDeg));  // kN/m
  EXPECT_NEAR(thesis_baseline_T(c) / 1e3, T, 1e-6 * T);
  EXPECT_NEAR(ala2001_baseline_T(c) / 1e3, kPi * D * sigma_0 * std::tan(0.8 * 38.0 * kDeg), 1e-9);
}

TEST(GuidelineBaselines, MissingInputsAreReported) {
  cases::CaseDefinition c = cases::read_case_file(kCases + "pullout_rough_34.yaml");
  c.measured.critical_displacement.reset();
  EXPECT_THROW(thesis_baseline_T(c), std::invalid_argument);
  c.ala_coating.clear();
  EXPECT_THROW(ala2001_baseline_T(c), std::invalid_argument);
}

}  // namespace
}  // namespace aspi::report
