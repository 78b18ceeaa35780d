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
  double h;  // forward-difference step in z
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

/// Forward-difference Jacobian with an absolute step in z (GSL's own steps relative to |z|,
/// which is 0 at the centre of a parameter's range).
int jacobian_callback(const gsl_vector* z, void* params, gsl_matrix* J) {
  Context& c = *static_cast<Context*>(params);
  const std::size_t p = c.tr->size();
  std::vector<double> x = to_x(*c.tr, z);
  const std::vector<double> r0 = (*c.fn)(x);
  ++c.evaluations;
  if (r0.size() != c.n) return GSL_EBADLEN;
  for (std::size_t j = 0; j < p; ++j) {
    std::vector<double> xp = x;
    xp[j] = (*c.tr)[j].x(gsl_vector_get(z, j) + c.h);
    const std::vector<double> r1 = (*c.fn)(xp);
    ++c.evaluations;
    if (r1.size() != c.n) return GSL_EBADLEN;
    for (std::size_t i = 0; i < c.n; ++i) {
      const double a = std::isfinite(r0[i]) ? r0[i] : 1e3;
      const double b = std::isfinite(r1[i]) ? r1[i] : 1e3;
      gsl_matrix_set(J, i, j, (b - a) / c.h);
    }
  }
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
  Context ctx{&residuals, &tr, n, options.fd_step};
  gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
  fp.trs = gsl_multifit_nlinear_trs_lm;
  gsl_multifit_nlinear_fdf fdf;
  fdf.f = residual_callback;
  fdf.df = jacobian_callback;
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
    throw core::ComputationError("calibration fit", "GSL multifit_nlinear failed at every start: " +
                                                        result.starts.front().status);
  }

  // Jacobian at the optimum with respect to relative parameter changes, over the parameters not
  // pinned at a bound (a pinned one has dx/dz ~ 0 and is reported as such, not as a zero
  // singular value that would void every other standard deviation).
  std::vector<double> scale(p), slope(p);
  std::vector<std::size_t> free;
  for (std::size_t j = 0; j < p; ++j) {
    const double f = tr[j].fraction(z_best[j]);
    if (f >= 0.005 && f <= 0.995) free.push_back(j);
  }
  const std::size_t q = free.size();
  result.std_dev.assign(p, std::numeric_limits<double>::infinity());
  result.correlation.assign(p, std::vector<double>(p, 0.0));
  for (std::size_t j = 0; j < p; ++j) result.correlation[j][j] = 1.0;
  result.weakest_direction.assign(p, 0.0);
  std::vector<std::vector<double>> V_full(p, std::vector<double>(q > 0 ? q : 1, 0.0));
  std::vector<bool> held(p, false);
  if (q > 0) {
    std::vector<std::vector<double>> column(q, std::vector<double>(n));  // J, column by column
    for (std::size_t c = 0; c < q; ++c) {
      const std::size_t j = free[c];
      slope[j] = tr[j].slope(z_best[j]);
      scale[j] = result.x[j] != 0.0 ? std::abs(result.x[j]) : (tr[j].hi - tr[j].lo);
      std::vector<double> zp = z_best;
      zp[j] += options.fd_step;
      std::vector<double> xp(p);
      for (std::size_t k = 0; k < p; ++k) xp[k] = tr[k].x(zp[k]);
      const std::vector<double> rp = residuals(xp);
      ++ctx.evaluations;
      // dr/d(dx/x) = dr/dz / (dx/dz) * x
      for (std::size_t i = 0; i < n; ++i) {
        const double ri = std::isfinite(rp[i]) ? rp[i] : 1e3;  // as the solver saw it
        const double dj = (ri - result.residuals[i]) / options.fd_step / slope[j] * scale[j];
        column[c][i] = std::isfinite(dj) ? dj : 0.0;
      }
    }
    // Singular values and right singular vectors (v[c][k]) of the columns `cols` of J.
    struct Svd {
      std::vector<double> s;
      std::vector<std::vector<double>> v;
    };
    auto svd = [&](const std::vector<std::size_t>& cols) {
      const std::size_t m = cols.size();
      GslMatrix J(n, m);
      for (std::size_t c = 0; c < m; ++c)
        for (std::size_t i = 0; i < n; ++i) gsl_matrix_set(J.m, i, c, column[cols[c]][i]);
      GslMatrix V(m, m);
      GslVector S(m), work(m);
      gsl_linalg_SV_decomp(J.m, V.m, S.v, work.v);
      Svd d{std::vector<double>(m), std::vector<std::vector<double>>(m, std::vector<double>(m))};
      for (std::size_t k = 0; k < m; ++k) d.s[k] = gsl_vector_get(S.v, k);
      for (std::size_t c = 0; c < m; ++c)
        for (std::size_t k = 0; k < m; ++k) d.v[c][k] = gsl_matrix_get(V.m, c, k);
      return d;
    };
    std::vector<std::size_t> kept(q);
    for (std::size_t c = 0; c < q; ++c) kept[c] = c;
    const Svd all = svd(kept);
    result.singular_values = all.s;
    for (std::size_t c = 0; c < q; ++c) {
      result.weakest_direction[free[c]] = all.v[c][q - 1];
      for (std::size_t k = 0; k < q; ++k) V_full[free[c]][k] = all.v[c][k];
    }
    const double s_max = all.s.front();
    auto is_null = [s_max](double s) { return !(s > 1e-12 * s_max); };
    // A direction of singular value 0 would void every standard deviation. Where it is one
    // parameter alone (one without any effect at the optimum, e.g. a switch that has saturated),
    // hold that parameter at its fitted value and repeat: the others' standard deviations are then
    // those with it fixed. A null direction that mixes parameters (only a combination matters)
    // leaves every standard deviation infinite, and the correlations show the combination.
    Svd d = all;
    bool singular = false;
    for (;;) {
      std::size_t null = d.s.size();
      for (std::size_t k = 0; k < d.s.size(); ++k)
        if (is_null(d.s[k])) null = k;
      if (null == d.s.size()) break;
      std::size_t carrier = 0;
      for (std::size_t c = 1; c < kept.size(); ++c)
        if (std::abs(d.v[c][null]) > std::abs(d.v[carrier][null])) carrier = c;
      if (std::abs(d.v[carrier][null]) < 0.99) {
        singular = true;
        break;
      }
      held[free[kept[carrier]]] = true;
      kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(carrier));
      if (kept.empty()) break;
      d = svd(kept);
    }
    const std::size_t m = kept.size();
    const double dof = n > m ? static_cast<double>(n - m) : 1.0;
    const double s2 = 2.0 * result.cost / dof;
    // Cov_rel = s2 V S^-2 V^T over the parameters kept (the pseudo-inverse where singular)
    std::vector<std::vector<double>> cov(m, std::vector<double>(m, 0.0));
    for (std::size_t k = 0; k < m; ++k) {
      if (is_null(d.s[k])) continue;
      for (std::size_t a = 0; a < m; ++a)
        for (std::size_t b = 0; b < m; ++b)
          cov[a][b] += s2 * d.v[a][k] * d.v[b][k] / (d.s[k] * d.s[k]);
    }
    for (std::size_t a = 0; a < m; ++a) {
      const std::size_t ja = free[kept[a]];
      if (!singular) result.std_dev[ja] = std::sqrt(cov[a][a]) * scale[ja];
      for (std::size_t b = 0; b < m; ++b)
        result.correlation[ja][free[kept[b]]] = cov[a][a] > 0 && cov[b][b] > 0
                                                    ? cov[a][b] / std::sqrt(cov[a][a] * cov[b][b])
                                                    : (a == b ? 1.0 : 0.0);
    }
  }
  result.evaluations = ctx.evaluations;
  gsl_set_error_handler(old_handler);
  const double s_max = result.singular_values.empty() ? 0.0 : result.singular_values.front();
  char buf[200];
  for (std::size_t j = 0; j < p; ++j) {
    const double f = tr[j].fraction(z_best[j]);
    std::string why;
    if (f < 0.005 || f > 0.995) {
      why = f < 0.5 ? "pinned at its lower bound" : "pinned at its upper bound";
    } else if (held[j]) {
      why =
          "no effect on the residuals at the optimum (a direction of singular value 0); held at "
          "its fitted value for the others' standard deviations";
    } else if (!(result.std_dev[j] <= 0.5 * scale[j])) {
      std::snprintf(buf, sizeof buf, "relative standard deviation %.2g",
                    result.std_dev[j] / scale[j]);
      why = buf;
    } else {
      for (std::size_t k = 0; k < result.singular_values.size(); ++k) {
        const double ratio = result.singular_values[k] / s_max;
        if (ratio < 1e-3 && std::abs(V_full[j][k]) > 0.5) {
          std::snprintf(buf, sizeof buf,
                        "dominates a direction with singular value %.2g of the largest", ratio);
          why = buf;
        }
      }
    }
    if (!why.empty()) result.unconstrained.push_back(parameters[j].name + ": " + why);
  }
  return result;
}

}  // namespace aspi::calibration
