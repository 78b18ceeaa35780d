// Implicit integration and consistent tangent of the CNS interface model (docs/theory.md section
// 2).
#include "interface/cns_interface_model.hpp"
#include "interface/small_lu.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <string>
#include <unsupported/Eigen/AutoDiff>

namespace aspi::interface {

namespace {

constexpr int kUnknowns = 6;  // tau1, sigma1, dlambda, e1, alpha1, zeta1
// Derivatives with respect to the unknowns only: the end-of-step gradients u1 and v1 enter the
// residual linearly (R0 through -K_t du, R1 through K_n dv), so dR/d[u1, v1] is written out.
using Derivs = Eigen::Matrix<double, kUnknowns, 1>;
// Scaled residual below which one more Newton update is final (its successor is ~1e-14).
constexpr double kQuadratic = 1e-7;
using Ad = Eigen::AutoDiffScalar<Derivs>;

std::string fmt_sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", x);
  return buf;
}

struct StepInput {
  double tau0, sigma0, e0, alpha0, zeta0;
  double u0, v0, u1, v1;
  double s;      // slip direction
  bool plastic;  // false: dlambda is held at zero
};

/// Plastic opening (m) over a plastic step of length dl: its stress-dilatancy part from the
/// end-of-step state and the reversal contraction over the slip `against` the back-stress
/// (slip_against_back_stress), both limited by the room left to compact.
template <class T>
T plastic_opening(const CnsInterfaceParameters& p, const CnsRates<T>& r, const T& dl,
                  const T& against) {
  return r.d_stress * dl - p.A_z * r.room * against;
}

/// Backward-Euler residual of the rate equations; all moduli at the end of the step. Also gives
/// dR/d[u1, v1] (the only places the gradients enter).
void residual(const CnsInterfaceParameters& p, const CnsStepConstants& c, const StepInput& in,
              const Eigen::Matrix<Ad, kUnknowns, 1>& x, Eigen::Matrix<Ad, kUnknowns, 1>& R,
              Eigen::Matrix<double, kUnknowns, 2>& dR_dq) {
  const Ad& tau = x(0);
  const Ad& sigma = x(1);
  const Ad& dl = x(2);
  const Ad& e = x(3);
  const Ad& alpha = x(4);
  const Ad& zeta = x(5);
  const CnsRates<Ad> r = cns_rates<Ad>(p, c, in.s, tau, sigma, e, alpha, zeta);
  const double du = in.u1 - in.u0;
  const double dv = in.v1 - in.v0;
  const double scale = std::max(in.sigma0 + c.bishop_shift + c.attraction, 1.0);
  dR_dq.setZero();
  dR_dq(0, 0) = -r.K_t.value() / scale;
  dR_dq(1, 1) = r.K_n.value() / scale;
  // Fabric terms over the step: the back-stress relaxes exactly, and the reversal contraction
  // and band memory follow the slip against it integrated along the step (docs/theory.md
  // section 2); the stress-dilatancy and hardening use the end-of-step state (backward Euler).
  const Ad against = slip_against_back_stress<Ad>(p, in.s, in.alpha0, dl);
  const Ad opening = plastic_opening(p, r, dl, against);
  R(0) = (tau - in.tau0 - r.K_t * (du - in.s * dl)) / scale;
  R(1) = (sigma - in.sigma0 + r.K_n * (dv - opening)) / scale;
  if (in.plastic) {
    R(2) = (r.K_p * dl - in.s * ((tau - in.tau0) - r.eta * (sigma - in.sigma0))) / scale;
  } else {
    R(2) = dl * c.h;
  }
  R(3) = e - in.e0 - (1.0 + e) * opening / c.t_s;
  R(4) = alpha - back_stress_after<Ad>(p, in.s, in.alpha0, dl);
  using std::exp;
  R(5) = (1.0 - zeta) - (1.0 - in.zeta0) * exp(-p.c_zeta * p.A_z * r.room * r.formed * against);
}

struct Solution {
  Eigen::Matrix<double, kUnknowns, 1> x;
  Eigen::Matrix<double, kUnknowns, kUnknowns> J;  // dR/dx at the solution
  Eigen::Matrix<double, kUnknowns, 2> Jq;         // dR/d[u1, v1]
  bool converged = false;
  std::string why;
};

/// Newton iterations from the start of the step, or from `guess` where given.
Solution solve(const CnsInterfaceParameters& p, const CnsStepConstants& c, const StepInput& in,
               const Eigen::Matrix<double, kUnknowns, 1>* guess = nullptr) {
  Solution sol;
  Eigen::Matrix<double, kUnknowns, 1> x;
  x << in.tau0, in.sigma0, 0.0, in.e0, in.alpha0, in.zeta0;
  if (guess) {
    x = *guess;
    if (!in.plastic) x(2) = 0.0;
  }
  auto evaluate = [&](const Eigen::Matrix<double, kUnknowns, 1>& xv,
                      Eigen::Matrix<double, kUnknowns, 1>& Rv) -> bool {
    Eigen::Matrix<Ad, kUnknowns, 1> xa;
    for (int i = 0; i < kUnknowns; ++i) xa(i) = Ad(xv(i), kUnknowns, i);
    if (xv(1) + c.bishop_shift + c.attraction <= 0.0) return false;  // loss of contact
    Eigen::Matrix<Ad, kUnknowns, 1> Ra;
    residual(p, c, in, xa, Ra, sol.Jq);
    for (int i = 0; i < kUnknowns; ++i) {
      Rv(i) = Ra(i).value();
      if (!std::isfinite(Rv(i))) return false;
      sol.J.row(i) = Ra(i).derivatives().transpose();
    }
    return true;
  };
  Eigen::Matrix<double, kUnknowns, 1> R;
  if (!evaluate(x, R)) {
    sol.why = "effective normal stress not positive at the start of the step";
    return sol;
  }
  for (int it = 0; it < 40; ++it) {
    const double norm0 = R.lpNorm<Eigen::Infinity>();
    if (norm0 < 1e-13) {
      sol.x = x;
      sol.converged = true;
      return sol;
    }
    const Eigen::Matrix<double, kUnknowns, 1> dx =
        SmallLu<kUnknowns>(sol.J).solve(Eigen::Matrix<double, kUnknowns, 1>(-R));
    if (!dx.allFinite()) break;
    // Newton converges quadratically here: after this update the residual is far below the
    // tolerance, so it is taken without another evaluation (J and dR/dq stay those at x, a
    // tangent error of the order of |dx|).
    if (norm0 < kQuadratic) {
      sol.x = x + dx;
      sol.converged = true;
      return sol;
    }
    // Backtracking keeps the iterate inside the admissible region (sigma* > 0).
    double step = 1.0;
    Eigen::Matrix<double, kUnknowns, 1> xt, Rt;
    bool accepted = false;
    for (int ls = 0; ls < 12; ++ls, step *= 0.5) {
      xt = x + step * dx;
      if (evaluate(xt, Rt) && Rt.lpNorm<Eigen::Infinity>() < (1.0 - 1e-4 * step) * norm0 + 1e-14) {
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      // Accept a full step when already tiny: round-off floor rather than failure.
      if (norm0 < 1e-8) {
        sol.x = x;
        sol.converged = evaluate(x, R);
        return sol;
      }
      sol.why = "local Newton line search failed (scaled residual " + fmt_sci(norm0) +
                ", plastic " + std::to_string(in.plastic) + ")";
      return sol;
    }
    x = xt;
    R = Rt;
  }
  if (R.lpNorm<Eigen::Infinity>() < 1e-8) {
    sol.x = x;
    sol.converged = true;
    return sol;
  }
  sol.why = "local Newton did not converge in 40 iterations";
  return sol;
}

}  // namespace

CnsInterfaceModel::CnsInterfaceModel(CnsInterfaceParameters parameters, std::string name)
    : p_(parameters) {
  p_.validate();
  info_.name = std::move(name);
  info_.internal_names = {"void_ratio", "back_stress", "band_memory", "plastic_slip",
                          "plastic_opening"};
  info_.internal_units = {"-", "-", "-", "m", "m"};
}

CnsStepConstants CnsInterfaceModel::constants_at(const ExternalState& external) const {
  CnsStepConstants c;
  const double S_r = p_.swrc.degree_of_saturation(external.suction);
  const double air = 1.0 - S_r;  // no bridges in saturated (or dry, s = 0) soil
  c.bishop_shift = std::pow(S_r, p_.kappa_int) * external.suction;
  c.attraction = (p_.c_int + p_.c_s * air) / p_.M_c;
  c.e_Gamma = p_.e_Gamma + p_.de_Gamma_s * air;
  // The band thickens as the bridges shrink; h = h_hat / t_s follows it, and the bridges'
  // stiffening multiplies h_hat. Exactly t_s and h when t_b = h_b = 0.
  c.t_s = p_.t_b == 0.0 ? p_.t_s : p_.t_s * std::pow(S_r, -p_.t_b);
  c.h = p_.h * (1.0 + p_.h_b * air) * (p_.t_s / c.t_s);
  return c;
}

PointState CnsInterfaceModel::initial_state(double sigma_n0, const ExternalState&) const {
  PointState st;
  st.gradients = {0.0, 0.0};
  st.forces = {0.0, sigma_n0};
  st.internal.assign(kCount, 0.0);
  st.internal[kVoidRatio] = p_.e_0;
  return st;
}

IntegrationStatus CnsInterfaceModel::integrate(StepData& data) const {
  const PointState& s0 = data.s0;
  PointState& s1 = data.s1;
  const CnsStepConstants c = constants_at(data.external);
  StepInput in{};
  in.tau0 = s0.forces[0];
  in.sigma0 = s0.forces[1];
  in.e0 = s0.internal[kVoidRatio];
  in.alpha0 = s0.internal[kBackStress];
  in.zeta0 = s0.internal[kBandMemory];
  in.u0 = s0.gradients[0];
  in.v0 = s0.gradients[1];
  in.u1 = s1.gradients[0];
  in.v1 = s1.gradients[1];
  const double du = in.u1 - in.u0;
  in.s = du > 0.0 ? 1.0 : du < 0.0 ? -1.0 : (in.tau0 >= 0.0 ? 1.0 : -1.0);

  // A repeated trial from the same start (a section's equilibrium iterations) starts at the
  // last solution; the plastic multiplier is recovered from the plastic slip.
  Eigen::Matrix<double, kUnknowns, 1> guess;
  const bool warm = data.warm_start && s1.internal.size() == static_cast<std::size_t>(kCount);
  if (warm)
    guess << s1.forces[0], s1.forces[1],
        std::max(0.0, in.s * (s1.internal[kPlasticSlip] - s0.internal[kPlasticSlip])),
        s1.internal[kVoidRatio], s1.internal[kBackStress], s1.internal[kBandMemory];
  // Plastic first; an elastic step shows as a negative multiplier, or as a plastic solution
  // that does not exist. A warm start that fails is retried from the start of the step.
  const StepInput given = in;
  Solution sol;
  for (const Eigen::Matrix<double, kUnknowns, 1>* start :
       {warm ? &guess : nullptr, static_cast<decltype(&guess)>(nullptr)}) {
    in = given;
    in.plastic = true;
    sol = solve(p_, c, in, start);
    if (sol.converged && sol.x(2) < 0.0) {
      in.plastic = false;
      sol = solve(p_, c, in, start);
    } else if (!sol.converged) {
      StepInput el = in;
      el.plastic = false;
      Solution sel = solve(p_, c, el, start);
      if (sel.converged) {
        const CnsRates<double> r =
            cns_rates<double>(p_, c, in.s, sel.x(0), sel.x(1), sel.x(3), sel.x(4), sel.x(5));
        const double load = in.s * ((sel.x(0) - in.tau0) - r.eta * (sel.x(1) - in.sigma0));
        if (load <= 0.0 || r.K_p <= 0.0) {
          in = el;
          sol = sel;
        }
      }
    }
    if (sol.converged || !start) break;
  }
  if (!sol.converged) {
    data.message = sol.why;
    data.rdt = 0.25;
    return IntegrationStatus::failed;
  }
  s1.forces = {sol.x(0), sol.x(1)};
  s1.internal = s0.internal;
  s1.internal[kVoidRatio] = sol.x(3);
  s1.internal[kBackStress] = sol.x(4);
  s1.internal[kBandMemory] = sol.x(5);
  const double dl = sol.x(2);
  const CnsRates<double> r1 =
      cns_rates<double>(p_, c, in.s, sol.x(0), sol.x(1), sol.x(3), sol.x(4), sol.x(5));
  s1.internal[kPlasticSlip] = s0.internal[kPlasticSlip] + in.s * dl;
  s1.internal[kPlasticOpening] =
      s0.internal[kPlasticOpening] +
      plastic_opening(p_, r1, dl, slip_against_back_stress<double>(p_, in.s, in.alpha0, dl));

  if (data.tangent_request == TangentRequest::consistent) {
    // Implicit function theorem: dx/dq = -J^{-1} dR/dq, q = [u1, v1].
    const Eigen::Matrix<double, kUnknowns, 2> dxdq =
        SmallLu<kUnknowns>(sol.J).solve(Eigen::Matrix<double, kUnknowns, 2>(-sol.Jq));
    data.tangent = {dxdq(0, 0), dxdq(0, 1), dxdq(1, 0), dxdq(1, 1)};
  }
  // A step much longer than the hardening length 1/h is integrated but not vouched for.
  data.rdt = std::min(10.0, 0.5 / std::max(c.h * dl, 1e-30));
  data.message.clear();
  return IntegrationStatus::reliable;
}

}  // namespace aspi::interface
