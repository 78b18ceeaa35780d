// One-dimensional marginal distributions of uncertain inputs, reached from a standard normal.
#pragma once

#include <string>

namespace aspi::uq {

/// A marginal distribution in the input's own SI unit. Every sample is drawn as a standard
/// normal z and mapped by x = F^-1(Phi(z)) (the Gaussian copula's last step; Nataf 1962), in a
/// form exact in the tails for each kind.
class Marginal {
 public:
  enum class Kind { normal, lognormal, uniform, truncated_normal };

  /// Normal with mean `mean` and standard deviation `sd` > 0.
  static Marginal normal(double mean, double sd);
  /// Lognormal with mean `mean` > 0 and standard deviation `sd` > 0 of the variable itself
  /// (not of its logarithm): sigma_ln^2 = ln(1 + (sd/mean)^2), mu_ln = ln(mean) - sigma_ln^2/2.
  static Marginal lognormal(double mean, double sd);
  /// Uniform on [lower, upper], lower < upper.
  static Marginal uniform(double lower, double upper);
  /// Normal(mu, sigma) restricted to [lower, upper] (either may be infinite), lower < upper.
  /// mu and sigma are the parent normal's, not the truncated distribution's moments.
  static Marginal truncated_normal(double mu, double sigma, double lower, double upper);

  /// The value for a standard normal z (any finite z).
  double from_standard_normal(double z) const;
  double cdf(double x) const;  ///< F(x)
  double mean() const;         ///< the distribution's mean (closed form)
  double sd() const;           ///< the distribution's standard deviation (closed form)
  Kind kind() const { return kind_; }
  std::string describe() const;  ///< e.g. "lognormal(mean 0.5, sd 0.1)"

 private:
  Marginal(Kind kind, double p1, double p2, double p3, double p4)
      : kind_(kind), p1_(p1), p2_(p2), p3_(p3), p4_(p4) {}
  Kind kind_;
  // normal: mean, sd; lognormal: mu_ln, sigma_ln, mean, sd; uniform: lower, upper;
  // truncated normal: mu, sigma, lower, upper.
  double p1_, p2_, p3_, p4_;
};

}  // namespace aspi::uq
