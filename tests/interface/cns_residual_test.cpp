// Unit tests of the CNS model's hand-written residual Jacobian: against automatic differentiation
// over every branch of the rate equations, and against central finite differences.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

#include "interface/cns_residual.hpp"

namespace {

using namespace aspi::interface;

CnsStepConstants step_constants() {
  CnsStepConstants c;
  c.bishop_shift = 4e3;  // a partly saturated band: the shift and attraction enter sigma*
  c.attraction = 1.5e3;
  c.e_Gamma = 0.78;
  c.h = 2000.0;
  c.t_s = 3.75e-3;
  return c;
}

// Which branches of cns_rates and of the fabric terms a state takes.
struct Branches {
  bool room_inside, room_clamped, formed_inside, formed_clamped, dilating, contracting,
      against_short, against_long, against_none;
};

Branches branches_of(const CnsInterfaceParameters& p, const CnsStepConstants& c,
                     const CnsStepInput& in, const CnsVector& x) {
  const CnsRates<double> r = cns_rates<double>(p, c, in.s, x(0), x(1), x(3), x(4), x(5));
  const double e_c = x(3) - r.psi;
  const double room_raw = (x(3) - p.e_min) / (e_c - p.e_min);
  const double formed_raw = 1.0 + r.psi / p.psi_formed;
  const double a0 = -in.s * in.alpha0;
  const double l_zero = a0 > 0.0 ? std::log((a0 + p.M_c) / p.M_c) / p.c_alpha : 0.0;
  const double d_raw = p.A_d * (in.s * r.eta - p.M_c * std::exp(p.n_d * r.psi)) / p.M_c;
  return {room_raw > 0.0 && room_raw < 1.0,
          room_raw <= 0.0 || room_raw >= 1.0,
          formed_raw > 0.0 && formed_raw < 1.0,
          formed_raw <= 0.0 || formed_raw >= 1.0,
          d_raw > 0.0,
          d_raw <= 0.0,
          a0 > 0.0 && x(2) < l_zero,
          a0 > 0.0 && x(2) >= l_zero,
          a0 <= 0.0};
}

// Random states (fixed seed) over the region a pipeline's points reach and past it: both slip
// directions, back-stress with and against the slip, plastic and elastic steps, loose and dense
// bands (room and formed clamped and not).
TEST(CnsResidual, HandWrittenJacobianEqualsAutomaticDifferentiation) {
  const CnsInterfaceParameters p;
  const CnsStepConstants c = step_constants();
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  Branches seen{};
  for (int trial = 0; trial < 4000; ++trial) {
    CnsStepInput in{};
    in.s = trial % 2 == 0 ? 1.0 : -1.0;
    in.sigma0 = 5e3 + 195e3 * U(rng);
    in.tau0 = (1.6 * U(rng) - 0.8) * in.sigma0;
    in.e0 = 0.50 + 0.35 * U(rng);
    in.alpha0 = 1.4 * U(rng) - 0.7;
    in.zeta0 = 0.9 * U(rng);
    in.u0 = 1e-3 * U(rng);
    in.v0 = 1e-4 * U(rng);
    in.u1 = in.u0 + in.s * 2e-3 * U(rng);
    in.v1 = in.v0 + 2e-4 * (U(rng) - 0.5);
    in.plastic = trial % 5 != 0;
    CnsVector x;
    const double sigma = in.sigma0 * (0.5 + U(rng));
    x << (1.6 * U(rng) - 0.8) * sigma, sigma, 3e-3 * U(rng) * (in.plastic ? 1.0 : 0.0),
        0.50 + 0.35 * U(rng), 1.4 * U(rng) - 0.7, 0.9 * U(rng);
    const Branches b = branches_of(p, c, in, x);
    seen.room_inside |= b.room_inside;
    seen.room_clamped |= b.room_clamped;
    seen.formed_inside |= b.formed_inside;
    seen.formed_clamped |= b.formed_clamped;
    seen.dilating |= b.dilating;
    seen.contracting |= b.contracting;
    seen.against_short |= b.against_short;
    seen.against_long |= b.against_long;
    seen.against_none |= b.against_none;
    CnsResidual hand, ad;
    cns_residual(p, c, in, x, hand);
    cns_residual_autodiff(p, c, in, x, ad);
    for (int i = 0; i < kCnsUnknowns; ++i) {
      EXPECT_NEAR(hand.R(i), ad.R(i), 1e-14 * std::max(1.0, std::abs(ad.R(i))))
          << "trial " << trial << " row " << i;
      const double row = std::max(1.0, ad.J.row(i).cwiseAbs().maxCoeff());
      for (int j = 0; j < kCnsUnknowns; ++j)
        EXPECT_NEAR(hand.J(i, j), ad.J(i, j), 1e-12 * row)
            << "trial " << trial << " dR" << i << "/dx" << j;
      for (int j = 0; j < 2; ++j) EXPECT_EQ(hand.Jq(i, j), ad.Jq(i, j));
    }
    // The structure cns_solve relies on, in the reference Jacobian: row 0 has only tau, sigma_n
    // and dlambda, the alpha column only row 4.
    for (int j : {3, 4, 5}) EXPECT_EQ(ad.J(0, j), 0.0) << "trial " << trial;
    for (int i : {0, 1, 2, 3, 5}) EXPECT_EQ(ad.J(i, 4), 0.0) << "trial " << trial;
    EXPECT_EQ(ad.J(4, 4), 1.0);
    // The structured solve against the full pivoting LU of the same Jacobian.
    const Eigen::Matrix<double, kCnsUnknowns, 2> B = -hand.Jq;
    const Eigen::Matrix<double, kCnsUnknowns, 2> X = cns_solve<2>(hand.J, B);
    const Eigen::Matrix<double, kCnsUnknowns, 2> expected = hand.J.fullPivLu().solve(B);
    EXPECT_LT((hand.J * X - B).norm(), 1e-10 * (hand.J.norm() * X.norm() + B.norm()))
        << "trial " << trial;
    EXPECT_LT((X - expected).norm(), 1e-8 * expected.norm()) << "trial " << trial;
    if (HasFailure()) break;
  }
  // Every branch was exercised.
  EXPECT_TRUE(seen.room_inside && seen.room_clamped);
  EXPECT_TRUE(seen.formed_inside && seen.formed_clamped);
  EXPECT_TRUE(seen.dilating && seen.contracting);
  EXPECT_TRUE(seen.against_short && seen.against_long && seen.against_none);
}

// An independent check of the same Jacobian: central differences at states away from the kinks
// of the clamps and of the fabric terms.
TEST(CnsResidual, HandWrittenJacobianMatchesFiniteDifferences) {
  const CnsInterfaceParameters p;
  const CnsStepConstants c = step_constants();
  CnsStepInput in{};
  in.sigma0 = 40e3;
  in.tau0 = 5e3;
  in.e0 = 0.60;
  in.zeta0 = 0.2;
  in.u0 = 1e-3;
  in.v0 = 2e-5;
  in.v1 = 3e-5;
  in.plastic = true;
  for (double s : {1.0, -1.0}) {
    in.s = s;
    in.alpha0 = -0.3 * s;  // against the slip: the fabric terms act
    in.u1 = in.u0 + s * 5e-4;
    CnsVector x;
    x << 12e3 * s, 42e3, 1e-4, 0.73, 0.1 * s, 0.25;  // room and formed inside (0, 1)
    CnsResidual at;
    cns_residual(p, c, in, x, at);
    const CnsVector h = (CnsVector() << 1.0, 1.0, 1e-9, 1e-7, 1e-7, 1e-7).finished();
    // Typical changes of the unknowns: dR over them is checked to 1e-9 absolute.
    const CnsVector typical = (CnsVector() << 1e4, 1e4, 1e-4, 0.1, 0.1, 0.1).finished();
    for (int j = 0; j < kCnsUnknowns; ++j) {
      CnsVector xp = x, xm = x;
      xp(j) += h(j);
      xm(j) -= h(j);
      CnsResidual rp, rm;
      cns_residual(p, c, in, xp, rp);
      cns_residual(p, c, in, xm, rm);
      const CnsVector fd = (rp.R - rm.R) / (2.0 * h(j));
      for (int i = 0; i < kCnsUnknowns; ++i)
        EXPECT_NEAR(at.J(i, j), fd(i), 1e-6 * std::abs(fd(i)) + 1e-9 / typical(j))
            << "s " << s << " dR" << i << "/dx" << j;
    }
  }
}

}  // namespace
