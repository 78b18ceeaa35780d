// Summary statistics of a sample: mean, standard deviation, quantiles, exceedance probability.
#include "uq/sample_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "uq/normal_distribution.hpp"

namespace aspi::uq {

double mean(const std::vector<double>& x) {
  if (x.empty()) throw std::invalid_argument("the mean of an empty sample");
  double s = 0.0;
  for (double v : x) s += v;
  return s / double(x.size());
}

double standard_deviation(const std::vector<double>& x) {
  if (x.size() < 2) return 0.0;
  const double m = mean(x);
  double s = 0.0;
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / double(x.size() - 1));
}

double quantile(std::vector<double> x, double p) {
  if (x.empty()) throw std::invalid_argument("a quantile of an empty sample");
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("a quantile needs p in [0, 1]");
  std::sort(x.begin(), x.end());
  const double h = (double(x.size()) - 1.0) * p;
  const std::size_t lo = std::size_t(std::floor(h));
  const std::size_t hi = std::min(x.size() - 1, lo + 1);
  return x[lo] + (h - double(lo)) * (x[hi] - x[lo]);
}

namespace {

void check(std::size_t count, std::size_t trials, double confidence) {
  if (trials == 0 || count > trials)
    throw std::invalid_argument("a proportion needs 0 <= count <= trials, trials > 0");
  if (!(confidence > 0.0 && confidence < 1.0))
    throw std::invalid_argument("a confidence level must lie in (0, 1)");
}

// P(X >= k) for X ~ Binomial(n, p), summed in logs.
double upper_tail(std::size_t k, std::size_t n, double p) {
  if (k == 0) return 1.0;
  if (p <= 0.0) return 0.0;
  if (p >= 1.0) return 1.0;
  double s = 0.0;
  for (std::size_t j = k; j <= n; ++j)
    s += std::exp(std::lgamma(double(n) + 1) - std::lgamma(double(j) + 1) -
                  std::lgamma(double(n - j) + 1) + double(j) * std::log(p) +
                  double(n - j) * std::log1p(-p));
  return std::min(1.0, s);
}

// The p in [0, 1] where the increasing function f(p) = target, by bisection.
template <class F>
double solve_increasing(F f, double target) {
  double a = 0.0, b = 1.0;
  for (int it = 0; it < 200 && b - a > 1e-15; ++it) {
    const double m = 0.5 * (a + b);
    (f(m) < target ? a : b) = m;
  }
  return 0.5 * (a + b);
}

}  // namespace

Proportion wilson_interval(std::size_t k, std::size_t n, double confidence) {
  check(k, n, confidence);
  const double z = normal_quantile(0.5 * (1.0 + confidence));
  const double p = double(k) / double(n), nn = double(n);
  const double centre = (p + z * z / (2 * nn)) / (1 + z * z / nn);
  const double half = z / (1 + z * z / nn) * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn));
  // At k = 0 (k = n) the lower (upper) score bound is exactly 0 (1); the formula leaves round-off.
  return {k, n, p, k == 0 ? 0.0 : std::max(0.0, centre - half),
          k == n ? 1.0 : std::min(1.0, centre + half)};
}

Proportion clopper_pearson_interval(std::size_t k, std::size_t n, double confidence) {
  check(k, n, confidence);
  const double alpha = 1.0 - confidence;
  Proportion r{k, n, double(k) / double(n), 0.0, 1.0};
  // Lower: P(X >= k | p) = alpha/2; upper: P(X <= k | p) = alpha/2, i.e. P(X >= k+1 | p) =
  // 1 - alpha/2. Both tails increase with p.
  if (k > 0) r.low = solve_increasing([&](double p) { return upper_tail(k, n, p); }, alpha / 2);
  if (k < n)
    r.high = solve_increasing([&](double p) { return upper_tail(k + 1, n, p); }, 1 - alpha / 2);
  return r;
}

}  // namespace aspi::uq
