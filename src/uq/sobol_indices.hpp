// First-order and total Sobol indices from the Saltelli pick-freeze design, with bootstrap
// intervals.
#pragma once

#include <cstdint>
#include <vector>

namespace aspi::uq {

/// One input's indices and their bootstrap percentile intervals.
struct SobolIndex {
  double first = 0.0, first_low = 0.0, first_high = 0.0;  ///< S_i (-)
  double total = 0.0, total_low = 0.0, total_high = 0.0;  ///< S_Ti (-)
};

/// The model outputs of the pick-freeze design (Saltelli et al. 2010): f_A and f_B at N points
/// of two independent matrices A and B, and f_AB[i] at A with its column i taken from B.
struct SobolDesignOutputs {
  std::vector<double> f_A, f_B;
  std::vector<std::vector<double>> f_AB;  ///< one vector of N per input
};

/// S_i = (1/N) sum (f_B - f_0) (f_ABi - f_A) / V (Saltelli et al. 2010, table 2 (b), on outputs
/// centred by their pooled mean f_0: the same expectation, V_i, with a far smaller variance when
/// the mean is large against the spread) and
/// S_Ti = (1/2N) sum (f_A - f_ABi)^2 / V (Jansen 1999; Saltelli et al. 2010, table 2 (f)), with V
/// the variance of f_A and f_B pooled. Intervals: `resamples` bootstrap resamples of the N rows
/// (Efron & Tibshirani 1993, percentile method) at `confidence`, from counters of `seed`.
/// Throws std::invalid_argument for inconsistent sizes or a zero variance.
std::vector<SobolIndex> sobol_indices(const SobolDesignOutputs& outputs, std::size_t resamples,
                                      double confidence, std::uint64_t seed);

}  // namespace aspi::uq
