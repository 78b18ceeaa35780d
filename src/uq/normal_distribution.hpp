// The standard normal distribution: density, cumulative distribution and its inverse.
#pragma once

namespace aspi::uq {

double normal_pdf(double z);  ///< standard normal density (-)
double normal_cdf(double z);  ///< Phi(z) (-)
/// Phi^-1(p) for p in (0, 1): Acklam's rational approximation refined by one Halley step on
/// erfc (relative error near machine precision). Throws std::domain_error outside (0, 1).
double normal_quantile(double p);

}  // namespace aspi::uq
