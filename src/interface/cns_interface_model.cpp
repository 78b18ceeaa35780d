// Implicit integration and consistent tangent of the CNS interface model (docs/theory.md section
// 2).
#include "interface/cns_interface_model.hpp"
#include "interface/cns_residual.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <string>

namespace aspi::interface {

namespace {

constexpr int kUnknowns = kCnsUnknowns;  // tau1, sigma1, dlambda, e1, alpha1, zeta1
// Scaled residual below which one more Newton update is final (its successor is ~1e-14).
constexpr double kQuadratic = 1e-7;
// StepData::memory: the slip direction, [u1, v1] and dx/d[u1, v1] (row-major) of the last step.
constexpr int kMemory = 3 + 2 * kUnknowns;

std::string fmt_sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", x);
  return buf;
}

using StepInput = CnsStepInput;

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
  CnsResidual res;
  auto evaluate = [&](const Eigen::Matrix<double, kUnknowns, 1>& xv,
                      Eigen::Matrix<double, kUnknowns, 1>& Rv) -> bool {
    if (xv(1) + c.bishop_shift + c.attraction <= 0.0) return false;  // loss of contact
    cns_residual(p, c, in, xv, res);
    for (int i = 0; i < kUnknowns; ++i)
      if (!std::isfinite(res.R(i))) return false;
    Rv = res.R;
    sol.J = res.J;
    sol.Jq = res.Jq;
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
        cns_solve<1>(sol.J, Eigen::Matrix<double, kUnknowns, 1>(-R));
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
  // last solution; the plastic multiplier is recovered from the plastic slip. With the last
  // integration's derivatives dx/d[u1, v1] kept (memory), the start moves along them to the new
  // gradients (a first-order predictor: the Newton iterations then start a second-order distance
  // from the solution). A first trial from a start always starts there, so that a substep's
  // result does not depend on which trials came before it.
  Eigen::Matrix<double, kUnknowns, 1> guess;
  const bool warm = data.warm_start && s1.internal.size() == static_cast<std::size_t>(kCount);
  if (warm) {
    guess << s1.forces[0], s1.forces[1],
        std::max(0.0, in.s * (s1.internal[kPlasticSlip] - s0.internal[kPlasticSlip])),
        s1.internal[kVoidRatio], s1.internal[kBackStress], s1.internal[kBandMemory];
    if (data.memory_size == kMemory && data.memory[0] == in.s) {
      const double dq[2] = {in.u1 - data.memory[1], in.v1 - data.memory[2]};
      Eigen::Matrix<double, kUnknowns, 1> predicted = guess;
      for (int i = 0; i < kUnknowns; ++i)
        predicted(i) += data.memory[3 + 2 * i] * dq[0] + data.memory[4 + 2 * i] * dq[1];
      predicted(2) = std::max(0.0, predicted(2));
      if (predicted(1) + c.bishop_shift + c.attraction > 0.0) guess = predicted;  // in contact
    }
  }
  data.memory_size = 0;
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
        cns_solve<2>(sol.J, Eigen::Matrix<double, kUnknowns, 2>(-sol.Jq));
    data.tangent = {dxdq(0, 0), dxdq(0, 1), dxdq(1, 0), dxdq(1, 1)};
    data.memory[0] = in.s;
    data.memory[1] = in.u1;
    data.memory[2] = in.v1;
    for (int i = 0; i < kUnknowns; ++i) {
      data.memory[3 + 2 * i] = dxdq(i, 0);
      data.memory[4 + 2 * i] = dxdq(i, 1);
    }
    data.memory_size = kMemory;
  }
  // A step much longer than the hardening length 1/h is integrated but not vouched for.
  data.rdt = std::min(10.0, 0.5 / std::max(c.h * dl, 1e-30));
  data.message.clear();
  return IntegrationStatus::reliable;
}

}  // namespace aspi::interface
