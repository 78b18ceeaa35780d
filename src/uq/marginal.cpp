// One-dimensional marginal distributions of uncertain inputs, reached from a standard normal.
#include "uq/marginal.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "uq/normal_distribution.hpp"

namespace aspi::uq {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

Marginal Marginal::normal(double mean, double sd) {
  require(std::isfinite(mean) && std::isfinite(sd) && sd > 0.0,
          "a normal marginal needs a finite mean and a standard deviation > 0");
  return Marginal(Kind::normal, mean, sd, 0.0, 0.0);
}

Marginal Marginal::lognormal(double mean, double sd) {
  require(std::isfinite(mean) && std::isfinite(sd) && mean > 0.0 && sd > 0.0,
          "a lognormal marginal needs a mean > 0 and a standard deviation > 0");
  const double s2 = std::log1p((sd / mean) * (sd / mean));
  return Marginal(Kind::lognormal, std::log(mean) - 0.5 * s2, std::sqrt(s2), mean, sd);
}

Marginal Marginal::uniform(double lower, double upper) {
  require(std::isfinite(lower) && std::isfinite(upper) && lower < upper,
          "a uniform marginal needs finite bounds lower < upper");
  return Marginal(Kind::uniform, lower, upper, 0.0, 0.0);
}

Marginal Marginal::truncated_normal(double mu, double sigma, double lower, double upper) {
  require(std::isfinite(mu) && std::isfinite(sigma) && sigma > 0.0,
          "a truncated normal needs a finite mu and sigma > 0");
  require(!std::isnan(lower) && !std::isnan(upper) && lower < upper,
          "a truncated normal needs bounds lower < upper");
  const double a = (lower - mu) / sigma, b = (upper - mu) / sigma;
  require(normal_cdf(b) - normal_cdf(a) > 1e-12 || normal_cdf(-a) - normal_cdf(-b) > 1e-12,
          "a truncated normal's bounds hold no probability of the parent normal");
  return Marginal(Kind::truncated_normal, mu, sigma, lower, upper);
}

double Marginal::from_standard_normal(double z) const {
  switch (kind_) {
    case Kind::normal:
      return p1_ + p2_ * z;
    case Kind::lognormal:
      return std::exp(p1_ + p2_ * z);
    case Kind::uniform:
      // Phi in the half where it is accurate, so that the tails do not round to a bound.
      return z <= 0.0 ? p1_ + (p2_ - p1_) * normal_cdf(z) : p2_ - (p2_ - p1_) * normal_cdf(-z);
    case Kind::truncated_normal: {
      const double a = (p3_ - p1_) / p2_, b = (p4_ - p1_) / p2_;
      double x;
      if (z <= 0.0) {
        // Lower half: p = Phi(a) + Phi(z) (Phi(b) - Phi(a)).
        const double p = normal_cdf(a) + normal_cdf(z) * (normal_cdf(b) - normal_cdf(a));
        x = normal_quantile(p);
      } else {
        // Upper half by symmetry: q = Phi(-b) + Phi(-z) (Phi(-a) - Phi(-b)), x = -Phi^-1(q).
        const double q = normal_cdf(-b) + normal_cdf(-z) * (normal_cdf(-a) - normal_cdf(-b));
        x = -normal_quantile(q);
      }
      // Round-off may step a hair past a bound; the value stays inside [lower, upper].
      return std::min(p4_, std::max(p3_, p1_ + p2_ * x));
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double Marginal::cdf(double x) const {
  switch (kind_) {
    case Kind::normal:
      return normal_cdf((x - p1_) / p2_);
    case Kind::lognormal:
      return x <= 0.0 ? 0.0 : normal_cdf((std::log(x) - p1_) / p2_);
    case Kind::uniform:
      return x <= p1_ ? 0.0 : x >= p2_ ? 1.0 : (x - p1_) / (p2_ - p1_);
    case Kind::truncated_normal: {
      if (x <= p3_) return 0.0;
      if (x >= p4_) return 1.0;
      const double a = normal_cdf((p3_ - p1_) / p2_), b = normal_cdf((p4_ - p1_) / p2_);
      return (normal_cdf((x - p1_) / p2_) - a) / (b - a);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

namespace {

// Truncated-normal moments (Johnson, Kotz & Balakrishnan 1994, section 10.1). phi(+-inf) = 0.
struct TruncatedMoments {
  double mean, var;
};
TruncatedMoments truncated_moments(double mu, double sigma, double lower, double upper) {
  const double a = (lower - mu) / sigma, b = (upper - mu) / sigma;
  const double pa = std::isfinite(a) ? normal_pdf(a) : 0.0;
  const double pb = std::isfinite(b) ? normal_pdf(b) : 0.0;
  const double apa = std::isfinite(a) ? a * pa : 0.0, bpb = std::isfinite(b) ? b * pb : 0.0;
  const double Z = normal_cdf(b) - normal_cdf(a);
  const double m = (pa - pb) / Z;
  return {mu + sigma * m, sigma * sigma * (1.0 + (apa - bpb) / Z - m * m)};
}

}  // namespace

double Marginal::mean() const {
  switch (kind_) {
    case Kind::normal:
      return p1_;
    case Kind::lognormal:
      return p3_;
    case Kind::uniform:
      return 0.5 * (p1_ + p2_);
    case Kind::truncated_normal:
      return truncated_moments(p1_, p2_, p3_, p4_).mean;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double Marginal::sd() const {
  switch (kind_) {
    case Kind::normal:
      return p2_;
    case Kind::lognormal:
      return p4_;
    case Kind::uniform:
      return (p2_ - p1_) / std::sqrt(12.0);
    case Kind::truncated_normal:
      return std::sqrt(truncated_moments(p1_, p2_, p3_, p4_).var);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

std::string Marginal::describe() const {
  std::ostringstream o;
  switch (kind_) {
    case Kind::normal:
      o << "normal(mean " << p1_ << ", sd " << p2_ << ")";
      break;
    case Kind::lognormal:
      o << "lognormal(mean " << p3_ << ", sd " << p4_ << ")";
      break;
    case Kind::uniform:
      o << "uniform(" << p1_ << ", " << p2_ << ")";
      break;
    case Kind::truncated_normal:
      o << "truncated_normal(mu " << p1_ << ", sigma " << p2_ << ", [" << p3_ << ", " << p4_
        << "])";
      break;
  }
  return o.str();
}

}  // namespace aspi::uq
