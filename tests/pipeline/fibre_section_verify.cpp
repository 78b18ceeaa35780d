// Verification of the pipe fibre section against closed forms: EA, EI, the fully plastic moment
// and axial force of a thin tube and its N-M interaction M/M_p = cos(pi/2 N/N_p).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "pipeline/fibre_section.hpp"

namespace {

using namespace aspi::pipeline;

SteelLaw perfectly_plastic() {
  SteelLaw s;
  s.kind = SteelLaw::Kind::bilinear;
  s.sigma_y = 448e6;
  s.sigma_u = 448e6;  // no hardening
  return s;
}

SectionResponse respond(const FibreSection& sec, double e0, double kv, double kw,
                        double sigma_h = 0.0) {
  std::vector<FibreState> c(sec.fibres()), t(sec.fibres());
  const double e[3] = {e0, kv, kw};
  SectionResponse r;
  sec.response(c.data(), e, sigma_h, t.data(), r);
  return r;
}

TEST(FibreSectionVerify, ElasticSectionIsEAandEI) {
  const PipeProperties pipe;
  const double EA = pipe.E * pipe.area(), EI = pipe.E * pipe.second_moment();
  SteelLaw elastic;
  for (const FibreSection& sec :
       {FibreSection(pipe, elastic, 16), FibreSection(pipe, perfectly_plastic(), 16)}) {
    const SectionResponse r = respond(sec, 1e-4, 2e-4, -3e-4);  // fibre strains < yield
    EXPECT_NEAR(r.s[0], EA * 1e-4, 1e-10 * EA * 1e-4);
    EXPECT_NEAR(r.s[1], EI * 2e-4, 1e-10 * EI * 2e-4);
    EXPECT_NEAR(r.s[2], -EI * 3e-4, 1e-10 * EI * 3e-4);
    EXPECT_NEAR(r.D[0][0], EA, 1e-10 * EA);
    EXPECT_NEAR(r.D[1][1], EI, 1e-10 * EI);
    EXPECT_NEAR(r.D[2][2], EI, 1e-10 * EI);
    EXPECT_NEAR(r.D[0][1], 0.0, 1e-10 * EI);
    EXPECT_NEAR(r.D[1][2], 0.0, 1e-10 * EI);
  }
}

TEST(FibreSectionVerify, FullyPlasticMomentConvergesWithTheFibreCount) {
  const PipeProperties pipe;
  const SteelLaw law = perfectly_plastic();
  const double D_m = pipe.D - pipe.t;
  const double M_p = D_m * D_m * pipe.t * law.sigma_y;  // thin tube
  const double kappa = 2000.0 * law.sigma_y / pipe.E / (0.5 * D_m);
  double previous = 1.0;
  for (int n : {16, 32, 64}) {
    const FibreSection sec(pipe, law, n);
    // Bending in a plane between the axes: the resultant is what counts.
    const SectionResponse r = respond(sec, 0.0, kappa * std::cos(0.3), kappa * std::sin(0.3));
    const double M = std::hypot(r.s[1], r.s[2]);
    const double err = std::abs(M / M_p - 1.0);
    RecordProperty("M_over_Mp_" + std::to_string(n), std::to_string(M / M_p));
    EXPECT_LT(err, previous);
    previous = err;
  }
  EXPECT_LT(previous, 2e-3);  // 64 fibres; the thin-tube formula itself is off by ~t^2/D^2
}

TEST(FibreSectionVerify, FullyPlasticAxialForce) {
  const PipeProperties pipe;
  const SteelLaw law = perfectly_plastic();
  const FibreSection sec(pipe, law, 24);
  const double N_p = pipe.area() * law.sigma_y;
  const double eps = 50.0 * law.sigma_y / pipe.E;
  EXPECT_NEAR(respond(sec, eps, 0, 0).s[0], N_p, 1e-9 * N_p);
  EXPECT_NEAR(respond(sec, -eps, 0, 0).s[0], -N_p, 1e-9 * N_p);
  EXPECT_NEAR(respond(sec, eps, 0, 0).D[0][0], 0.0, 1e-9 * pipe.E * pipe.area());
}

TEST(FibreSectionVerify, AxialForceMomentInteractionOfATube) {
  const PipeProperties pipe;
  const SteelLaw law = perfectly_plastic();
  const int n = 64;
  const FibreSection sec(pipe, law, n);
  const double D_m = pipe.D - pipe.t;
  const double N_p = pipe.area() * law.sigma_y, M_p = D_m * D_m * pipe.t * law.sigma_y;
  const double kappa = 2000.0 * law.sigma_y / pipe.E / sec.fibre_radius();
  for (double nu : {0.2, 0.5, 0.8}) {
    // Plastic neutral axis at angle beta from the lateral axis: nu = 1 - 2 beta / pi.
    const double beta = 0.5 * M_PI * (1.0 - nu);
    const SectionResponse r = respond(sec, kappa * sec.fibre_radius() * std::cos(beta), kappa, 0);
    const double n_ratio = r.s[0] / N_p, m_ratio = std::abs(r.s[1]) / M_p;
    RecordProperty("M_over_Mp_at_N_" + std::to_string(nu), std::to_string(m_ratio));
    EXPECT_NEAR(n_ratio, nu, 1.0 / n);  // the neutral axis falls between fibres
    EXPECT_NEAR(m_ratio, std::cos(0.5 * M_PI * n_ratio), 5e-3);
  }
}

TEST(FibreSectionVerify, PressureReducesTheFullyPlasticAxialForceByTheVonMisesEllipse) {
  const PipeProperties pipe;
  const SteelLaw law = perfectly_plastic();
  const FibreSection sec(pipe, law, 16);
  const double sh = 0.5 * law.sigma_y;
  const double root = std::sqrt(law.sigma_y * law.sigma_y - 0.75 * sh * sh);
  const double eps = 50.0 * law.sigma_y / pipe.E;
  EXPECT_NEAR(respond(sec, eps, 0, 0, sh).s[0], pipe.area() * (0.5 * sh + root),
              1e-9 * pipe.area() * law.sigma_y);
  EXPECT_NEAR(respond(sec, -eps, 0, 0, sh).s[0], pipe.area() * (0.5 * sh - root),
              1e-9 * pipe.area() * law.sigma_y);
}

}  // namespace
