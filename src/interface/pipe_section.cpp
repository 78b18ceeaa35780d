// Pipe-section hybrid element: Newton solve of the CNS confinement at every circumferential point.
#include "interface/pipe_section.hpp"
#include "interface/small_lu.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

#include "core/constants.hpp"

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
  if (!(setup.D > 0.0)) throw std::invalid_argument("pipe diameter must be > 0");
  if (!(setup.unloading_ratio >= 1.0)) throw std::invalid_argument("unloading_ratio must be >= 1");
  if (!(setup.min_substep > 0.0) || !(setup.max_substep >= setup.min_substep))
    throw std::invalid_argument("substeps need 0 < min_substep <= max_substep");
  if (!(setup.substep_tolerance > 0.0))
    throw std::invalid_argument("substep_tolerance must be > 0");
  const double side = 0.5 * (1.0 + setup.K0) * setup.sigma_c;
  const std::array<double, kPoints> sigma_geo{setup.sigma_c, side, setup.K0 * setup.sigma_c, side,
                                              setup.sigma_c};
  double sum_cos2 = 0.0;
  for (int i = 0; i < kPoints; ++i) {
    cos_theta_[i] = std::cos(i * core::pi / 4.0);  // points every 45 degrees from the crown
    omega_[i] = (i == 0 || i == kPoints - 1) ? 1.0 / 8.0 : 2.0 / 8.0;
    sigma0_[i] = sigma_geo[i];
    sum_cos2 += omega_[i] * cos_theta_[i] * cos_theta_[i];
  }
  // Upward soil force F distributed as the translation mode -cos(theta) of the contact pressure:
  // sum_i omega_i pi D phi_i (-cos theta_i) = 1, so the invert carries it and the crown unloads.
  for (int i = 0; i < kPoints; ++i) phi_[i] = -cos_theta_[i] / (core::pi * setup.D * sum_cos2);
  points_.reserve(kPoints);
  for (int i = 0; i < kPoints; ++i)
    points_.emplace_back(model, initial_pressure(i), setup.external);
  w_ = w_committed_ = setup.vertical.displacement_for(setup.weight);
  scratch_ = points_[0].committed();
  u_committed_ = scratch_.gradients[0];
  n_internal_ = scratch_.internal.size();
  substep_committed_ = substep_trial_ = setup.min_substep;
}

double PipeSection::weighted_mean(const std::array<double, kPoints>& values) const {
  double sum = 0.0;
  for (int i = 0; i < kPoints; ++i) sum += omega_[i] * values[i];
  return sum;
}

double PipeSection::surroundings(double v, double v_max, double& slope) const {
  const double k = setup_.k_cns;
  if (v >= v_max) {
    slope = k;
    return k * v;
  }
  slope = k * setup_.unloading_ratio;
  return k * v_max - slope * (v_max - v);
}

void PipeSection::restart_points() {
  for (auto& p : points_) p.restart();
  points_at_committed_ = true;
}

bool PipeSection::trial(double u, std::string& why) {
  const double du = u - u_committed_;
  if (linearisable_ && std::abs(du) <= setup_.linear_slip) {
    // A slip increment far below every length of the model: the committed consistent tangent
    // answers it to second order, and the points stay at their committed state.
    if (!points_at_committed_) restart_points();
    w_ = w_committed_;
    linear_ = true;
    T_linear_ = T_committed_ + dT_du_committed_ * du;
    dT_du_ = dT_du_committed_;
    return true;
  }
  linear_ = false;
  points_at_committed_ = false;
  if (grid_substeps(u, why)) return true;
  // A failed grid substep: equal substeps four times finer, and finer again.
  const double pieces = std::ceil(std::abs(du) / setup_.min_substep - 1e-9);
  int n = static_cast<int>(std::min<double>(kMaxSubsteps, std::max(1.0, 4 * pieces)));
  for (;;) {
    if (substeps(u, n, why)) return true;
    if (n >= kMaxSubsteps) break;
    n = std::min(4 * n, kMaxSubsteps);
  }
  why += " (in " + std::to_string(n) + " substeps)";
  restart_points();
  w_ = w_committed_;
  return false;
}

PipeSection::GridPoint PipeSection::committed_grid_point() const {
  GridPoint g;
  g.slip = 0.0;
  g.next = first_substep_;
  for (int i = 0; i < kPoints; ++i) {
    g.opening[i] = points_[i].committed().gradients[1];
    g.forces[i] = points_[i].committed().forces;
  }
  return g;
}

PipeSection::GridPoint PipeSection::base_grid_point(double slip, double next) const {
  GridPoint g;
  g.slip = slip;
  g.next = next;
  for (int i = 0; i < kPoints; ++i) {
    g.opening[i] = points_[i].base().gradients[1];
    g.forces[i] = points_[i].base().forces;
  }
  return g;
}

double PipeSection::substep_error(const GridPoint& before, const GridPoint& at, double h) const {
  const double r = h / (at.slip - before.slip);
  double err = 0.0;
  for (int i = 0; i < kPoints; ++i)
    for (int c = 0; c < 2; ++c) {
      const double last = at.forces[i][c] - before.forces[i][c];
      const double now = points_[i].trial_state().forces[c] - at.forces[i][c];
      err = std::max(err, 0.5 * std::abs(now - r * last));
    }
  return err / std::max(setup_.sigma_c, 1e3);
}

void PipeSection::keep_state(int slot, int k, const GridPoint& before, const GridPoint& at) {
  if (records_.empty()) {
    records_.resize(kKeptStates + 2);
    internal_.resize(records_.size() * kPoints * n_internal_);
  }
  GridRecord& r = records_[static_cast<std::size_t>(slot)];
  r.index = k;
  r.at = at;
  r.before = before;
  r.v_max = v_max_trial_;
  double* q = internal_.data() + static_cast<std::size_t>(slot) * kPoints * n_internal_;
  for (int i = 0; i < kPoints; ++i) {
    const PointState& b = points_[i].base();
    r.u[i] = b.gradients;
    std::copy(b.internal.begin(), b.internal.end(), q + i * n_internal_);
  }
}

void PipeSection::load_state(int slot) {
  const GridRecord& r = records_[static_cast<std::size_t>(slot)];
  const double* q = internal_.data() + static_cast<std::size_t>(slot) * kPoints * n_internal_;
  for (int i = 0; i < kPoints; ++i) {
    scratch_.gradients = r.u[i];
    scratch_.forces = r.at.forces[i];
    std::copy(q + i * n_internal_, q + (i + 1) * n_internal_, scratch_.internal.begin());
    points_[i].set_base(scratch_);
  }
  v_max_trial_ = r.v_max;
}

void PipeSection::forget_grid() {
  kept_used_ = 0;
  tip_index_ = 0;
  stride_ = 1;
}

bool PipeSection::grid_substeps(double u, std::string& why) {
  const double u0 = u_committed_;
  const double sign = u >= u0 ? 1.0 : -1.0;
  const double length = std::abs(u - u0);
  const double eps = 1e-9 * setup_.min_substep;  // a grid slip this close to u is u
  const bool adaptive = setup_.max_substep > setup_.min_substep;
  const double tol = setup_.substep_tolerance;
  if (sign != chain_sign_) {
    forget_grid();
    chain_sign_ = sign;
  }
  first_substep_ = sign == direction_committed_ ? substep_committed_ : setup_.min_substep;
  // Start from the furthest kept grid state short of u: the tip, else a strided one, else the
  // committed state.
  const int tip_slot = kKeptStates + 1;
  int slot = -1;
  if (tip_index_ > 0 && records_[tip_slot].at.slip < length - eps) {
    slot = tip_slot;
  } else {
    for (int r = kept_used_ - 1; r >= 0 && slot < 0; --r)
      if (records_[static_cast<std::size_t>(r)].at.slip < length - eps) slot = r;
  }
  int k = 0;
  GridPoint before, at;
  if (slot < 0) {
    for (auto& p : points_) p.restart();
    v_max_trial_ = v_max_;
    at = committed_grid_point();
  } else {
    load_state(slot);
    const GridRecord& r = records_[static_cast<std::size_t>(slot)];
    k = r.index;
    at = r.at;
    before = r.before;
  }
  Eigen::Matrix<double, kPoints, 1> guess;
  // From grid point `at` (index k), the substep of length h, the openings predicted by the last
  // substep or, from the committed state, by its dv/du.
  auto equilibrate_from = [&](double h, std::string& message) {
    for (int i = 0; i < kPoints; ++i)
      guess(i) = k == 0 ? at.opening[i] + dv_du_committed_[i] * sign * h
                        : at.opening[i] +
                              h / (at.slip - before.slip) * (at.opening[i] - before.opening[i]);
    return equilibrate(u0 + sign * (at.slip + h), &guess, message);
  };
  // Extend the grid up to u. Each substep takes the length its predecessor set, so where the
  // grid steps end depends on the path alone, never on how far a trial reached.
  while (at.slip + at.next < length - eps) {
    if (k >= kMaxGrid) return false;
    const double h = at.next;
    if (!equilibrate_from(h, why)) return false;
    double next = h;
    if (adaptive && k >= 1) {  // the first substep has no earlier one to compare with
      const double err = substep_error(before, at, h);
      const double factor = err > 0.0 ? std::clamp(0.9 * std::sqrt(tol / err), 0.5, 2.0) : 2.0;
      next = std::clamp(h * factor, setup_.min_substep, setup_.max_substep);
    }
    for (int i = 0; i < kPoints; ++i) v_max_trial_[i] = std::max(v_max_trial_[i], opening(i));
    for (auto& p : points_) p.advance();
    before = at;
    at = base_grid_point(at.slip + h, next);
    ++k;
    // Keep every stride-th grid state not kept yet; thin them out when they would be too many.
    const int last = kept_used_ > 0 ? records_[static_cast<std::size_t>(kept_used_ - 1)].index : 0;
    if (k % stride_ == 0 && k > last) {
      keep_state(kept_used_++, k, before, at);
      if (kept_used_ > kKeptStates) {
        int kept = 0;
        for (int r = 0; r < kept_used_; ++r)
          if (records_[static_cast<std::size_t>(r)].index % (2 * stride_) == 0) {
            if (r != kept) {
              std::swap(records_[static_cast<std::size_t>(kept)],
                        records_[static_cast<std::size_t>(r)]);
              std::swap_ranges(internal_.begin() + r * kPoints * n_internal_,
                               internal_.begin() + (r + 1) * kPoints * n_internal_,
                               internal_.begin() + kept * kPoints * n_internal_);
            }
            ++kept;
          }
        kept_used_ = kept;
        stride_ *= 2;
      }
    }
  }
  if (k > tip_index_) {
    keep_state(tip_slot, k, before, at);
    tip_index_ = k;
  }
  if (!equilibrate_from(length - at.slip, why)) return false;
  for (int i = 0; i < kPoints; ++i) v_max_trial_[i] = std::max(v_max_trial_[i], opening(i));
  substep_trial_ = at.next;
  return true;
}

bool PipeSection::substeps(double u, int n, std::string& why) {
  const double u0 = u_committed_;
  for (auto& p : points_) p.restart();
  v_max_trial_ = v_max_;
  // Equal substeps: each starts its openings where the last two extrapolate to.
  Eigen::Matrix<double, kPoints, 1> v_last, v_guess;
  for (int k = 1; k <= n; ++k) {
    const double u_k = k == n ? u : u0 + (u - u0) * (static_cast<double>(k) / n);
    Eigen::Matrix<double, kPoints, 1> v_start;
    for (int i = 0; i < kPoints; ++i) v_start(i) = points_[i].base().gradients[1];
    if (k > 1) v_guess = 2.0 * v_start - v_last;
    if (!equilibrate(u_k, k > 1 ? &v_guess : nullptr, why)) return false;
    v_last = v_start;
    for (int i = 0; i < kPoints; ++i) v_max_trial_[i] = std::max(v_max_trial_[i], opening(i));
    if (k < n)
      for (auto& p : points_) p.advance();
  }
  substep_trial_ = setup_.min_substep;  // after a failure, start afresh
  return true;
}

bool PipeSection::equilibrate(double u, const Eigen::Matrix<double, kPoints, 1>* guess,
                              std::string& why) {
  // The surroundings' loading branch is that of the substep's start (v_max of the base).
  std::array<double, kPoints> v_max{};
  Eigen::Matrix<double, kPoints, 1> v;
  for (int i = 0; i < kPoints; ++i) {
    v(i) = points_[i].base().gradients[1];
    v_max[i] = std::max(v_max_trial_[i], v(i));
  }
  if (guess) v = *guess;
  const double scale = std::max(setup_.sigma_c, 1e3);
  ++integrated_substeps_;
  for (int it = 0; it < 40; ++it) {
    // Upward soil force for vertical equilibrium: F = W + pi D sum_j omega_j dsigma_j cos(theta_j),
    // dsigma_j the pressure change of the surroundings at point j.
    std::array<double, kPoints> ds{}, slope{};
    double F = setup_.weight;
    for (int j = 0; j < kPoints; ++j) {
      ds[j] = surroundings(v(j), v_max[j], slope[j]);
      F += core::pi * setup_.D * omega_[j] * ds[j] * cos_theta_[j];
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
        J(i, j) = -phi_[i] * slope[j] * core::pi * setup_.D * omega_[j] * cos_theta_[j];
      J(i, i) += points_[i].tangent()[3] - slope[i];
    }
    if (f.lpNorm<Eigen::Infinity>() < 1e-9 * scale) {
      try {
        w_ = setup_.vertical.displacement_for(F);
      } catch (const std::exception& e) {
        why = e.what();
        return false;
      }
      // Implicit function theorem on f(v; u) = 0: dv/du = -J^-1 df/du, df_i/du = dsigma_i/du.
      // With substeps this is the tangent of the last one, from its start.
      Eigen::Matrix<double, kPoints, 1> df_du;
      for (int i = 0; i < kPoints; ++i) df_du(i) = points_[i].tangent()[2];
      const Eigen::Matrix<double, kPoints, 1> dv_du =
          SmallLu<kPoints>(J).solve(Eigen::Matrix<double, kPoints, 1>(-df_du));
      double dtau = 0.0;
      for (int i = 0; i < kPoints; ++i) {
        dtau += omega_[i] * (points_[i].tangent()[0] + points_[i].tangent()[1] * dv_du(i));
        dv_du_[i] = dv_du(i);
      }
      dT_du_ = core::pi * setup_.D * dtau;
      return true;
    }
    const Eigen::Matrix<double, kPoints, 1> dv =
        SmallLu<kPoints>(J).solve(Eigen::Matrix<double, kPoints, 1>(-f));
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
  if (linear_) return;  // the points keep the state the linearisation is taken about
  forget_grid();
  T_committed_ = resistance();
  dT_du_committed_ = dT_du_;
  linearisable_ = true;
  for (int i = 0; i < kPoints; ++i) {
    points_[i].update();
    v_max_[i] = std::max(v_max_trial_[i], points_[i].committed().gradients[1]);
  }
  points_at_committed_ = true;
  u_committed_ = points_[0].committed().gradients[0];
  v_max_trial_ = v_max_;
  w_committed_ = w_;
  dv_du_committed_ = dv_du_;
  direction_committed_ = chain_sign_;  // the direction of the committed trial
  substep_committed_ = substep_trial_;
}

void PipeSection::revert() {
  linear_ = false;
  restart_points();  // a point's revert is its restart
  v_max_trial_ = v_max_;
  w_ = w_committed_;
}

void PipeSection::save(std::vector<double>& out) const {
  for (const auto& p : points_) p.save(out);
  out.insert(out.end(), v_max_.begin(), v_max_.end());
  out.push_back(w_committed_);
  out.push_back(linearisable_ ? 1.0 : 0.0);
  out.push_back(T_committed_);
  out.push_back(dT_du_committed_);
  out.insert(out.end(), dv_du_committed_.begin(), dv_du_committed_.end());
  out.push_back(direction_committed_);
  out.push_back(substep_committed_);
}

void PipeSection::restore(const double*& in) {
  for (auto& p : points_) p.restore(in);
  points_at_committed_ = true;
  u_committed_ = points_[0].committed().gradients[0];
  for (double& v : v_max_) v = *in++;
  v_max_trial_ = v_max_;
  w_committed_ = *in++;
  w_ = w_committed_;
  forget_grid();
  linearisable_ = *in++ != 0.0;
  T_committed_ = *in++;
  dT_du_committed_ = *in++;
  dT_du_ = dT_du_committed_;
  for (double& d : dv_du_committed_) d = *in++;
  dv_du_ = dv_du_committed_;
  direction_committed_ = *in++;
  substep_committed_ = *in++;
  linear_ = false;
}

double PipeSection::mean_shear_stress() const {
  if (linear_) return T_linear_ / (core::pi * setup_.D);
  std::array<double, kPoints> tau{};
  for (int i = 0; i < kPoints; ++i) tau[i] = points_[i].trial_state().forces[0];
  return weighted_mean(tau);
}

double PipeSection::resistance() const {
  if (linear_) return T_linear_;
  return core::pi * setup_.D * mean_shear_stress();
}

double PipeSection::mean_contact_pressure() const {
  std::array<double, kPoints> s{};
  for (int i = 0; i < kPoints; ++i) s[i] = points_[i].trial_state().forces[1];
  return weighted_mean(s);
}

}  // namespace aspi::interface
