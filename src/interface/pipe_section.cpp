// Pipe-section hybrid element: Newton solve of the CNS confinement at every circumferential point.
#include "interface/pipe_section.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace aspi::interface {

double VerticalSpring::displacement_for(double F) const {
  const double Q = F >= 0.0 ? Q_bearing : Q_uplift;
  const double dz = F >= 0.0 ? dz_bearing : dz_uplift;
  if (Q <= 0.0 || dz <= 0.0) throw std::invalid_argument("vertical spring needs Q > 0 and dz > 0");
  const double a = std::abs(F) / Q;
  if (a >= 1.0)
    throw std::runtime_error(std::string(F >= 0.0 ? "bearing" : "uplift") +
                             " capacity exceeded by the vertical contact force");
  const double w = 0.15 * dz * a / (1.0 - 0.85 * a);
  return F >= 0.0 ? w : -w;
}

const std::array<const char*, PipeSection::kPoints>& PipeSection::point_names() {
  static const std::array<const char*, kPoints> names{"crown", "shoulder", "springline", "haunch",
                                                      "invert"};
  return names;
}

PipeSection::PipeSection(const InterfaceModel& model, const PipeSectionSetup& setup)
    : setup_(setup) {
  constexpr double pi = 3.14159265358979323846;
  if (!(setup.D > 0.0)) throw std::invalid_argument("pipe diameter must be > 0");
  if (!(setup.unloading_ratio >= 1.0)) throw std::invalid_argument("unloading_ratio must be >= 1");
  const double side = 0.5 * (1.0 + setup.K0) * setup.sigma_c;
  const std::array<double, kPoints> sigma_geo{setup.sigma_c, side, setup.K0 * setup.sigma_c, side,
                                              setup.sigma_c};
  double sum_cos2 = 0.0;
  for (int i = 0; i < kPoints; ++i) {
    theta_[i] = i * pi / 4.0;
    omega_[i] = (i == 0 || i == kPoints - 1) ? 1.0 / 8.0 : 2.0 / 8.0;
    sigma0_[i] = sigma_geo[i];
    sum_cos2 += omega_[i] * std::cos(theta_[i]) * std::cos(theta_[i]);
  }
  // Upward soil force F distributed as the translation mode -cos(theta) of the contact pressure:
  // sum_i omega_i pi D phi_i (-cos theta_i) = 1, so the invert carries it and the crown unloads.
  for (int i = 0; i < kPoints; ++i) phi_[i] = -std::cos(theta_[i]) / (pi * setup.D * sum_cos2);
  for (int i = 0; i < kPoints; ++i)
    points_.emplace_back(model, initial_pressure(i), setup.external);
  w_ = w_committed_ = setup.vertical.displacement_for(setup.weight);
}

double PipeSection::weighted_mean(const std::array<double, kPoints>& values) const {
  double sum = 0.0;
  for (int i = 0; i < kPoints; ++i) sum += omega_[i] * values[i];
  return sum;
}

double PipeSection::surroundings(int i, double v, double& slope) const {
  const double k = setup_.k_cns;
  if (v >= v_max_[i]) {
    slope = k;
    return k * v;
  }
  slope = k * setup_.unloading_ratio;
  return k * v_max_[i] - slope * (v_max_[i] - v);
}

bool PipeSection::trial(double u, std::string& why) {
  constexpr double pi = 3.14159265358979323846;
  Eigen::Matrix<double, kPoints, 1> v;
  for (int i = 0; i < kPoints; ++i) v(i) = points_[i].committed().gradients[1];
  const double scale = std::max(setup_.sigma_c, 1e3);
  for (int it = 0; it < 40; ++it) {
    // Upward soil force for vertical equilibrium: F = W + pi D sum_j omega_j dsigma_j cos(theta_j),
    // dsigma_j the pressure change of the surroundings at point j.
    std::array<double, kPoints> ds{}, slope{};
    double F = setup_.weight;
    for (int j = 0; j < kPoints; ++j) {
      ds[j] = surroundings(j, v(j), slope[j]);
      F += pi * setup_.D * omega_[j] * ds[j] * std::cos(theta_[j]);
    }
    Eigen::Matrix<double, kPoints, 1> f;
    Eigen::Matrix<double, kPoints, kPoints> J;
    for (int i = 0; i < kPoints; ++i) {
      if (points_[i].trial(u, v(i)) != IntegrationStatus::reliable) {
        why = std::string(point_names()[i]) + ": " + points_[i].message();
        return false;
      }
      f(i) = points_[i].trial_state().forces[1] - (sigma0_[i] + ds[i] + phi_[i] * F);
      for (int j = 0; j < kPoints; ++j)
        J(i, j) = -phi_[i] * slope[j] * pi * setup_.D * omega_[j] * std::cos(theta_[j]);
      J(i, i) += points_[i].tangent()[3] - slope[i];
    }
    if (f.lpNorm<Eigen::Infinity>() < 1e-11 * scale) {
      try {
        w_ = setup_.vertical.displacement_for(F);
      } catch (const std::exception& e) {
        why = e.what();
        return false;
      }
      // Implicit function theorem on f(v; u) = 0: dv/du = -J^-1 df/du, df_i/du = dsigma_i/du.
      Eigen::Matrix<double, kPoints, 1> df_du;
      for (int i = 0; i < kPoints; ++i) df_du(i) = points_[i].tangent()[2];
      const Eigen::Matrix<double, kPoints, 1> dv_du = J.partialPivLu().solve(-df_du);
      double dtau = 0.0;
      for (int i = 0; i < kPoints; ++i)
        dtau += omega_[i] * (points_[i].tangent()[0] + points_[i].tangent()[1] * dv_du(i));
      dT_du_ = pi * setup_.D * dtau;
      return true;
    }
    const Eigen::Matrix<double, kPoints, 1> dv = J.partialPivLu().solve(-f);
    if (!dv.allFinite()) {
      why = "singular section Jacobian";
      return false;
    }
    v += dv;
  }
  why = "section Newton did not converge in 40 iterations";
  return false;
}

void PipeSection::update() {
  for (int i = 0; i < kPoints; ++i) {
    points_[i].update();
    v_max_[i] = std::max(v_max_[i], points_[i].committed().gradients[1]);
  }
  w_committed_ = w_;
}

void PipeSection::revert() {
  for (auto& p : points_) p.revert();
  w_ = w_committed_;
}

void PipeSection::save(std::vector<double>& out) const {
  for (const auto& p : points_) p.save(out);
  out.insert(out.end(), v_max_.begin(), v_max_.end());
  out.push_back(w_committed_);
}

void PipeSection::restore(const double*& in) {
  for (auto& p : points_) p.restore(in);
  for (double& v : v_max_) v = *in++;
  w_committed_ = *in++;
  w_ = w_committed_;
}

double PipeSection::mean_shear_stress() const {
  std::array<double, kPoints> tau{};
  for (int i = 0; i < kPoints; ++i) tau[i] = points_[i].trial_state().forces[0];
  return weighted_mean(tau);
}

double PipeSection::resistance() const {
  constexpr double pi = 3.14159265358979323846;
  return pi * setup_.D * mean_shear_stress();
}

double PipeSection::mean_contact_pressure() const {
  std::array<double, kPoints> s{};
  for (int i = 0; i < kPoints; ++i) s[i] = points_[i].trial_state().forces[1];
  return weighted_mean(s);
}

}  // namespace aspi::interface
