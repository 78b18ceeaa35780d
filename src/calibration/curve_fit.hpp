// Bounded nonlinear least squares (GSL multifit_nlinear, trust region) with fit-quality outputs.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace aspi::calibration {

/// One fitted parameter's bounds and start (any units, the residual function's).
struct BoundedParameter {
  std::string name;
  double start = 0.0;
  double lo = 0.0;  ///< lo < start < hi
  double hi = 0.0;
};

/// Residuals r(x) (dimensionless, already weighted); must keep its length for every x. A
/// residual function that cannot evaluate x (a model failure) should return large residuals, not
/// throw.
using ResidualFunction = std::function<std::vector<double>(const std::vector<double>& x)>;

struct FitOptions {
  int starts = 3;           ///< the given start plus starts-1 spread (Halton) points
  int max_iterations = 60;  ///< trust-region iterations per start
  double fd_step = 1e-4;    ///< forward-difference step in the transformed variables
};

struct StartOutcome {
  std::vector<double> start;  ///< starting point
  std::vector<double> x;      ///< where it ended
  double cost = 0.0;          ///< 0.5 sum r^2 at x
  int iterations = 0;
  std::string status;  ///< GSL's reason for stopping
};

struct FitResult {
  std::vector<double> x;          ///< best parameters
  std::vector<double> residuals;  ///< r(x)
  double cost = 0.0;              ///< 0.5 sum r^2
  int evaluations = 0;            ///< residual evaluations over all starts
  std::vector<StartOutcome> starts;
  /// Standard deviation of each parameter (same units) from s^2 (J^T J)^-1, s^2 = sum r^2 /
  /// (n - p), over the parameters not pinned at a bound; where J has a direction of singular
  /// value 0 that is one parameter alone (no effect at the optimum), that parameter is held at its
  /// fitted value and the others' come from the rest of J. +inf for pinned and held parameters,
  /// and for all where a null direction mixes parameters.
  std::vector<double> std_dev;
  std::vector<std::vector<double>> correlation;  ///< p x p
  /// Singular values of the Jacobian with respect to the relative parameter changes d x/x (or
  /// dx/(hi-lo) where x is 0) of the parameters not pinned at a bound, largest first, and the
  /// right singular vector of the smallest (0 for pinned parameters).
  std::vector<double> singular_values;
  std::vector<double> weakest_direction;
  /// Parameters the data do not constrain, each with the reason (pinned at a bound, held for a
  /// direction of singular value 0, relative standard deviation above 0.5, or dominating a
  /// direction whose singular value is below 1e-3 of the largest).
  std::vector<std::string> unconstrained;
};

/// Minimises 0.5 |r(x)|^2 subject to lo < x < hi. Bounds are enforced by a smooth transform
/// x = lo + (hi - lo) (1 + tanh z)/2 (in log x where 0 < lo and hi/lo >= 10); the solver is GSL's
/// Levenberg-Marquardt trust region with a forward-difference Jacobian in z (absolute step
/// fd_step). Throws
/// std::invalid_argument for bad bounds and core::ComputationError when GSL fails at every start.
FitResult fit_least_squares(const ResidualFunction& residuals,
                            const std::vector<BoundedParameter>& parameters,
                            const FitOptions& options);

}  // namespace aspi::calibration
