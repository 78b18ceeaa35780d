// First-order and total Sobol indices from the Saltelli pick-freeze design, with bootstrap
// intervals.
#include "uq/sobol_indices.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "uq/sample_statistics.hpp"
#include "uq/sample_stream.hpp"

namespace aspi::uq {

namespace {

struct Estimate {
  std::vector<double> first, total;
};

// The estimators over the rows `rows` (a bootstrap resample or 0..N-1).
Estimate estimate(const SobolDesignOutputs& o, const std::vector<std::size_t>& rows) {
  const double n = double(rows.size());
  double mean = 0.0;
  for (std::size_t r : rows) mean += o.f_A[r] + o.f_B[r];
  mean /= 2.0 * n;
  double var = 0.0;
  for (std::size_t r : rows)
    var += (o.f_A[r] - mean) * (o.f_A[r] - mean) + (o.f_B[r] - mean) * (o.f_B[r] - mean);
  var /= 2.0 * n - 1.0;
  Estimate e;
  for (const auto& f_AB : o.f_AB) {
    double s = 0.0, t = 0.0;
    for (std::size_t r : rows) {
      s += (o.f_B[r] - mean) * (f_AB[r] - o.f_A[r]);
      t += (o.f_A[r] - f_AB[r]) * (o.f_A[r] - f_AB[r]);
    }
    e.first.push_back(var > 0.0 ? s / n / var : std::nan(""));
    e.total.push_back(var > 0.0 ? t / (2.0 * n) / var : std::nan(""));
  }
  return e;
}

}  // namespace

std::vector<SobolIndex> sobol_indices(const SobolDesignOutputs& o, std::size_t resamples,
                                      double confidence, std::uint64_t seed) {
  const std::size_t N = o.f_A.size();
  if (N < 2 || o.f_B.size() != N || o.f_AB.empty())
    throw std::invalid_argument("Sobol indices need f_A and f_B of equal size >= 2 and f_AB");
  for (const auto& f : o.f_AB)
    if (f.size() != N) throw std::invalid_argument("Sobol indices: an f_AB has the wrong size");
  if (!(confidence > 0.0 && confidence < 1.0))
    throw std::invalid_argument("Sobol indices: confidence must lie in (0, 1)");
  std::vector<std::size_t> all(N);
  for (std::size_t r = 0; r < N; ++r) all[r] = r;
  const Estimate point = estimate(o, all);
  if (!std::isfinite(point.first.front()))
    throw std::invalid_argument("Sobol indices: the output does not vary over the samples");
  const std::size_t k = o.f_AB.size();
  std::vector<std::vector<double>> first(k), total(k);
  std::vector<std::size_t> rows(N);
  for (std::size_t b = 0; b < resamples; ++b) {
    for (std::size_t r = 0; r < N; ++r)
      rows[r] = std::min(N - 1, std::size_t(uniform01(seed, b, r) * double(N)));
    const Estimate e = estimate(o, rows);
    for (std::size_t i = 0; i < k; ++i) {
      first[i].push_back(e.first[i]);
      total[i].push_back(e.total[i]);
    }
  }
  const double lo = 0.5 * (1.0 - confidence), hi = 1.0 - lo;
  std::vector<SobolIndex> out(k);
  for (std::size_t i = 0; i < k; ++i) {
    out[i].first = point.first[i];
    out[i].total = point.total[i];
    if (resamples > 0) {
      out[i].first_low = quantile(first[i], lo);
      out[i].first_high = quantile(first[i], hi);
      out[i].total_low = quantile(total[i], lo);
      out[i].total_high = quantile(total[i], hi);
    } else {
      out[i].first_low = out[i].first_high = out[i].first;
      out[i].total_low = out[i].total_high = out[i].total;
    }
  }
  return out;
}

}  // namespace aspi::uq
