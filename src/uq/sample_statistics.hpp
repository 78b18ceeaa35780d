// Summary statistics of a sample: mean, standard deviation, quantiles, exceedance probability.
#pragma once

#include <cstddef>
#include <vector>

namespace aspi::uq {

double mean(const std::vector<double>& x);  ///< arithmetic mean; throws for an empty sample
/// Sample standard deviation (divisor n - 1); 0 for a single value.
double standard_deviation(const std::vector<double>& x);
/// The p-quantile, p in [0, 1], linear between order statistics (Hyndman & Fan 1996, type 7).
double quantile(std::vector<double> x, double p);

/// A binomial proportion k/n with its two-sided confidence interval.
struct Proportion {
  std::size_t count = 0, trials = 0;
  double estimate = 0.0, low = 0.0, high = 0.0;
};
/// Wilson's score interval (Wilson 1927; Brown, Cai & DasGupta 2001) at `confidence`.
Proportion wilson_interval(std::size_t count, std::size_t trials, double confidence);
/// Clopper-Pearson's exact interval (Clopper & Pearson 1934) at `confidence`.
Proportion clopper_pearson_interval(std::size_t count, std::size_t trials, double confidence);

}  // namespace aspi::uq
