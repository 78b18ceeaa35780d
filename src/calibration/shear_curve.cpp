// Direct-shear curves on a common travel grid: DEM means over seeds, model element tests, metrics.
#include "calibration/shear_curve.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "drivers/direct_shear.hpp"
#include "interface/cns_interface_model.hpp"

namespace aspi::calibration {

namespace {

/// Accumulates samples (travel, values) into equal travel bins.
class Binner {
 public:
  Binner(int points, double total) : n_(points), total_(total), sum_(points), count_(points, 0) {}
  void add(double travel, double u, double tau, double sigma, double v) {
    int k = static_cast<int>(travel / total_ * n_);
    k = std::clamp(k, 0, n_ - 1);
    sum_[k][0] += u;
    sum_[k][1] += tau;
    sum_[k][2] += sigma;
    sum_[k][3] += v;
    ++count_[k];
  }
  /// Bin means; empty bins take the linear interpolation of their neighbours.
  ShearCurve curve() const {
    ShearCurve c;
    std::vector<std::array<double, 4>> mean(n_);
    std::vector<int> filled;
    for (int k = 0; k < n_; ++k)
      if (count_[k] > 0) {
        for (int q = 0; q < 4; ++q) mean[k][q] = sum_[k][q] / count_[k];
        filled.push_back(k);
      }
    if (filled.empty()) throw std::runtime_error("no samples to bin");
    for (int k = 0; k < n_; ++k) {
      if (count_[k] > 0) continue;
      auto hi = std::lower_bound(filled.begin(), filled.end(), k);
      if (hi == filled.begin()) {
        mean[k] = mean[*hi];
      } else if (hi == filled.end()) {
        mean[k] = mean[filled.back()];
      } else {
        const int a = *(hi - 1), b = *hi;
        const double w = static_cast<double>(k - a) / (b - a);
        for (int q = 0; q < 4; ++q) mean[k][q] = (1 - w) * mean[a][q] + w * mean[b][q];
      }
    }
    for (int k = 0; k < n_; ++k) {
      c.travel.push_back((k + 0.5) * total_ / n_);
      c.displacement.push_back(mean[k][0]);
      c.tau.push_back(mean[k][1]);
      c.sigma_n.push_back(mean[k][2]);
      c.dilation.push_back(mean[k][3]);
    }
    return c;
  }

 private:
  int n_;
  double total_;
  std::vector<std::array<double, 4>> sum_;
  std::vector<int> count_;
};

}  // namespace

double programme_travel(const VirtualTest& t) {
  return t.cycles > 0 ? 4.0 * t.amplitude * t.cycles : t.displacement;
}

VirtualTest model_scale(const VirtualTest& dem_test, double f_s) {
  VirtualTest t = dem_test;
  t.displacement /= f_s;
  t.amplitude /= f_s;
  t.k_cns *= f_s;
  return t;
}

ShearCurve dem_mean_curve(const std::vector<DemCurve>& seeds, const VirtualTest& t, int points,
                          double f_s) {
  if (seeds.empty()) throw std::invalid_argument("dem_mean_curve: no DEM curves");
  const double total = programme_travel(t);
  std::vector<ShearCurve> per_seed;
  for (const DemCurve& c : seeds) {
    Binner b(points, total);
    double travel = 0.0;
    for (std::size_t i = 0; i < c.rows.size(); ++i) {
      const dem::ShearRecord& r = c.rows[i];
      if (i > 0) travel += std::abs(r.displacement - c.rows[i - 1].displacement) / f_s;
      const double tau = !t.cns && r.sigma_n > 0.0 ? r.tau * t.sigma_n / r.sigma_n : r.tau;
      b.add(travel, r.displacement / f_s, tau, r.sigma_n, r.dilation / f_s);
    }
    per_seed.push_back(b.curve());
  }
  ShearCurve m = per_seed.front();
  for (std::size_t s = 1; s < per_seed.size(); ++s)
    for (int k = 0; k < points; ++k) {
      m.displacement[k] += per_seed[s].displacement[k];
      m.tau[k] += per_seed[s].tau[k];
      m.sigma_n[k] += per_seed[s].sigma_n[k];
      m.dilation[k] += per_seed[s].dilation[k];
    }
  const double n = static_cast<double>(per_seed.size());
  for (int k = 0; k < points; ++k) {
    m.displacement[k] /= n;
    m.tau[k] /= n;
    m.sigma_n[k] /= n;
    m.dilation[k] /= n;
  }
  return m;
}

ShearCurve model_curve(const drivers::InterfaceDefinition& d, const VirtualTest& t, int points,
                       double step) {
  const interface::CnsInterfaceModel model(d.parameters);
  drivers::DirectShearSetup setup;
  setup.sigma_n0 = t.sigma_n;
  setup.normal =
      t.cns ? interface::NormalCondition::cns(t.k_cns) : interface::NormalCondition::cnl();
  setup.external.suction = t.suction;  // the model's S_r(s) follows from its retention curve
  if (t.cycles > 0) {
    setup.protocol.amplitude = t.amplitude;
    setup.protocol.cycles = t.cycles;
  } else {
    setup.protocol.monotonic_displacement = t.displacement;
  }
  setup.du = step;
  const std::vector<drivers::ShearRecord> rows = drivers::run_direct_shear(model, setup);
  Binner b(points, programme_travel(t));
  double travel = 0.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i > 0) travel += std::abs(rows[i].u - rows[i - 1].u);
    b.add(travel, rows[i].u, rows[i].tau, rows[i].sigma_n, rows[i].v);
  }
  return b.curve();
}

CurveMetrics curve_metrics(const ShearCurve& c) {
  CurveMetrics m;
  const std::size_t n = c.tau.size();
  std::size_t k_peak = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (c.tau[k] > c.tau[k_peak]) k_peak = k;
  m.peak_tau = c.tau[k_peak];
  m.peak_travel = c.travel[k_peak];
  const std::size_t from = n - std::max<std::size_t>(1, n / 5);
  for (std::size_t k = from; k < n; ++k) m.critical_tau += c.tau[k];
  m.critical_tau /= static_cast<double>(n - from);
  for (double v : c.dilation)
    if (std::abs(v) > std::abs(m.max_dilation)) m.max_dilation = v;
  m.final_dilation = c.dilation.back();
  return m;
}

FrictionAngles model_friction_angles(const drivers::InterfaceDefinition& d, double sigma_n,
                                     double step) {
  const interface::CnsInterfaceModel model(d.parameters);
  drivers::DirectShearSetup setup;
  setup.sigma_n0 = sigma_n;
  setup.protocol.monotonic_displacement = 12e-3;
  setup.du = std::max(step, 10e-6);
  const std::vector<drivers::ShearRecord> rows = drivers::run_direct_shear(model, setup);
  const double c_int = d.parameters.c_int;
  double peak = 0.0, crit = 0.0;
  for (const auto& r : rows) peak = std::max(peak, (r.tau - c_int) / r.sigma_n);
  const std::size_t from = rows.size() - std::max<std::size_t>(1, rows.size() / 5);
  for (std::size_t k = from; k < rows.size(); ++k) crit += (rows[k].tau - c_int) / rows[k].sigma_n;
  crit /= static_cast<double>(rows.size() - from);
  return {std::atan(peak), std::atan(crit)};
}

}  // namespace aspi::calibration
