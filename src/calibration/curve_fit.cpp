// Bounded nonlinear least squares (GSL multifit_nlinear, trust region) with fit-quality outputs.
#include "calibration/curve_fit.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>

#include "core/errors.hpp"

namespace aspi::calibration {

namespace {

/// x = lo + (hi - lo) (1 + tanh z)/2, in log space for wide positive ranges.
struct Transform {
  double lo, hi;
  bool log_scale;
  double a() const { return log_scale ? std::log(lo) : lo; }
  double b() const { return log_scale ? std::log(hi) : hi; }
  double x(double z) const {
    const double y = a() + (b() - a()) * 0.5 * (1.0 + std::tanh(z));
    return log_scale ? std::exp(y) : y;
  }
  double z(double x) const {
    const double y = log_scale ? std::log(x) : x;
    const double f = std::clamp((y - a()) / (b() - a()), 1e-12, 1.0 - 1e-12);
    return std::atanh(2.0 * f - 1.0);
  }
  double fraction(double z) const { return 0.5 * (1.0 + std::tanh(z)); }
  /// dx/dz
  double slope(double z) const {
    const double t = std::tanh(z);
    const double dy = (b() - a()) * 0.5 * (1.0 - t * t);
    return log_scale ? x(z) * dy : dy;
  }
};

double halton(int index, int base) {
  double f = 1.0, r = 0.0;
  for (int i = index; i > 0; i /= base) {
    f /= base;
    r += f * (i % base);
  }
  return r;
}

struct Context {
  const ResidualFunction* fn;
  const std::vector<Transform>* tr;
  std::size_t n;
  int evaluations = 0;
};

std::vector<double> to_x(const std::vector<Transform>& tr, const gsl_vector* z) {
  std::vector<double> x(tr.size());
  for (std::size_t j = 0; j < tr.size(); ++j) x[j] = tr[j].x(gsl_vector_get(z, j));
  return x;
}

int residual_callback(const gsl_vector* z, void* params, gsl_vector* f) {
  Context& c = *static_cast<Context*>(params);
  ++c.evaluations;
  const std::vector<double> r = (*c.fn)(to_x(*c.tr, z));
  if (r.size() != c.n) return GSL_EBADLEN;
  for (std::size_t i = 0; i < c.n; ++i) gsl_vector_set(f, i, std::isfinite(r[i]) ? r[i] : 1e3);
  return GSL_SUCCESS;
}

struct GslMatrix {
  gsl_matrix* m;
  GslMatrix(std::size_t r, std::size_t c) : m(gsl_matrix_calloc(r, c)) {}
  ~GslMatrix() { gsl_matrix_free(m); }
};
struct GslVector {
  gsl_vector* v;
  explicit GslVector(std::size_t n) : v(gsl_vector_calloc(n)) {}
  ~GslVector() { gsl_vector_free(v); }
};

double half_sum_sq(const std::vector<double>& r) {
  double s = 0.0;
  for (double v : r) s += v * v;
  return 0.5 * s;
}

}  // namespace

FitResult fit_least_squares(const ResidualFunction& residuals,
                            const std::vector<BoundedParameter>& parameters,
                            const FitOptions& options) {
  const std::size_t p = parameters.size();
  if (p == 0) throw std::invalid_argument("fit_least_squares: no parameters");
  std::vector<Transform> tr;
  for (const auto& q : parameters) {
    if (!(q.lo < q.start && q.start < q.hi))
      throw std::invalid_argument("fit_least_squares: " + q.name + ": need lo < start < hi");
    tr.push_back({q.lo, q.hi, q.lo > 0.0 && q.hi / q.lo >= 10.0});
  }
  std::vector<double> x0(p);
  for (std::size_t j = 0; j < p; ++j) x0[j] = parameters[j].start;
  const std::size_t n = residuals(x0).size();
  if (n < p) throw std::invalid_argument("fit_least_squares: fewer residuals than parameters");

  gsl_error_handler_t* old_handler = gsl_set_error_handler_off();
  Context ctx{&residuals, &tr, n};
  gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
  fp.trs = gsl_multifit_nlinear_trs_lm;
  fp.h_df = options.fd_step;
  gsl_multifit_nlinear_fdf fdf;
  fdf.f = residual_callback;
  fdf.df = nullptr;
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = p;
  fdf.params = &ctx;

  static const int primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47};
  FitResult result;
  result.cost = std::numeric_limits<double>::infinity();
  std::vector<double> z_best;
  for (int k = 0; k < std::max(1, options.starts); ++k) {
    GslVector z(p);
    StartOutcome out;
    for (std::size_t j = 0; j < p; ++j) {
      double zj = tr[j].z(x0[j]);
      if (k > 0) {
        const double f = 0.15 + 0.7 * halton(k, primes[j % 15]);
        zj = std::atanh(2.0 * f - 1.0);
      }
      gsl_vector_set(z.v, j, zj);
      out.start.push_back(tr[j].x(zj));
    }
    gsl_multifit_nlinear_workspace* w =
        gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fp, n, p);
    int info = 0;
    int status = gsl_multifit_nlinear_init(z.v, &fdf, w);
    if (status == GSL_SUCCESS)
      status = gsl_multifit_nlinear_driver(static_cast<std::size_t>(options.max_iterations), 1e-6,
                                           1e-6, 1e-8, nullptr, nullptr, &info, w);
    const gsl_vector* zs = gsl_multifit_nlinear_position(w);
    const gsl_vector* fs = gsl_multifit_nlinear_residual(w);
    out.x = to_x(tr, zs);
    std::vector<double> r(n);
    for (std::size_t i = 0; i < n; ++i) r[i] = gsl_vector_get(fs, i);
    out.cost = half_sum_sq(r);
    out.iterations = static_cast<int>(gsl_multifit_nlinear_niter(w));
    out.status = status == GSL_SUCCESS
                     ? (info == 1 ? "converged (small step)" : "converged (small gradient)")
                     : std::string(gsl_strerror(status));
    if (status == GSL_SUCCESS || status == GSL_EMAXITER || status == GSL_ENOPROG) {
      if (out.cost < result.cost) {
        result.cost = out.cost;
        result.x = out.x;
        result.residuals = r;
        z_best.assign(zs->data, zs->data + p);
      }
    }
    gsl_multifit_nlinear_free(w);
    result.starts.push_back(out);
  }
  if (z_best.empty()) {
    gsl_set_error_handler(old_handler);
    throw core::ComputationError("calibration fit",
                                 "GSL multifit_nlinear failed at every start: " +
                                     result.starts.front().status);
  }

  // Jacobian at the optimum with respect to relative parameter changes.
  std::vector<double> scale(p), slope(p);
  GslMatrix J(n, p);
  for (std::size_t j = 0; j < p; ++j) {
    slope[j] = tr[j].slope(z_best[j]);
    scale[j] = result.x[j] != 0.0 ? std::abs(result.x[j]) : (tr[j].hi - tr[j].lo);
    std::vector<double> zp = z_best;
    zp[j] += options.fd_step;
    std::vector<double> xp(p);
    for (std::size_t q = 0; q < p; ++q) xp[q] = tr[q].x(zp[q]);
    const std::vector<double> rp = residuals(xp);
    ++ctx.evaluations;
    // dr/d(dx/x) = dr/dz / (dx/dz) * x
    for (std::size_t i = 0; i < n; ++i)
      gsl_matrix_set(J.m, i, j,
                     (rp[i] - result.residuals[i]) / options.fd_step / slope[j] * scale[j]);
  }
  result.evaluations = ctx.evaluations;
  GslMatrix V(p, p);
  GslVector S(p), work(p);
  gsl_linalg_SV_decomp(J.m, V.m, S.v, work.v);
  gsl_set_error_handler(old_handler);
  for (std::size_t j = 0; j < p; ++j) result.singular_values.push_back(gsl_vector_get(S.v, j));
  for (std::size_t j = 0; j < p; ++j) result.weakest_direction.push_back(gsl_matrix_get(V.m, j, p - 1));
  const double s_max = result.singular_values.front();
  const double dof = n > p ? static_cast<double>(n - p) : 1.0;
  const double s2 = 2.0 * result.cost / dof;
  // Cov_rel = s2 V S^-2 V^T
  std::vector<std::vector<double>> cov(p, std::vector<double>(p, 0.0));
  bool singular = false;
  for (std::size_t k = 0; k < p; ++k) {
    const double sk = gsl_vector_get(S.v, k);
    if (!(sk > 1e-12 * s_max)) {
      singular = true;
      continue;
    }
    for (std::size_t a = 0; a < p; ++a)
      for (std::size_t b = 0; b < p; ++b)
        cov[a][b] += s2 * gsl_matrix_get(V.m, a, k) * gsl_matrix_get(V.m, b, k) / (sk * sk);
  }
  result.std_dev.resize(p);
  result.correlation.assign(p, std::vector<double>(p, 0.0));
  for (std::size_t a = 0; a < p; ++a) {
    result.std_dev[a] =
        singular ? std::numeric_limits<double>::infinity() : std::sqrt(cov[a][a]) * scale[a];
    for (std::size_t b = 0; b < p; ++b)
      result.correlation[a][b] = cov[a][a] > 0 && cov[b][b] > 0
                                     ? cov[a][b] / std::sqrt(cov[a][a] * cov[b][b])
                                     : (a == b ? 1.0 : 0.0);
  }
  char buf[200];
  for (std::size_t j = 0; j < p; ++j) {
    const double f = tr[j].fraction(z_best[j]);
    std::string why;
    if (f < 0.005 || f > 0.995) {
      why = f < 0.5 ? "pinned at its lower bound" : "pinned at its upper bound";
    } else if (!(result.std_dev[j] <= 0.5 * scale[j])) {
      std::snprintf(buf, sizeof buf, "relative standard deviation %.2g", result.std_dev[j] / scale[j]);
      why = buf;
    } else {
      for (std::size_t k = 0; k < p; ++k) {
        const double ratio = result.singular_values[k] / s_max;
        if (ratio < 1e-3 && std::abs(gsl_matrix_get(V.m, j, k)) > 0.5) {
          std::snprintf(buf, sizeof buf, "dominates a direction with singular value %.2g of the largest", ratio);
          why = buf;
        }
      }
    }
    if (!why.empty()) result.unconstrained.push_back(parameters[j].name + ": " + why);
  }
  return result;
}

}  // namespace aspi::calibration
