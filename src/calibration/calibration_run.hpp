// One calibration: gets the DEM curves (store or run), fits the model, collects fit statistics.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "calibration/calibration_spec.hpp"
#include "calibration/curve_fit.hpp"
#include "calibration/dem_retention.hpp"
#include "calibration/dem_test_store.hpp"
#include "calibration/shear_curve.hpp"

namespace aspi::calibration {

/// A test of the matrix with its DEM curves and the model's before and after the fit.
struct TestOutcome {
  VirtualTest test;           ///< at the model's scale (model_scale of the spec's test)
  std::vector<DemCurve> dem;  ///< one per seed
  ShearCurve dem_mean;        ///< mean over the seeds, binned
  ShearCurve start_model;     ///< the start model's element test
  ShearCurve fitted;          ///< the fitted model's element test
  CurveMetrics dem_metrics, fitted_metrics;
  double rmse_tau = 0.0;       ///< RMSE of the fitted tau against the DEM mean [Pa]
  double rmse_dilation = 0.0;  ///< RMSE of the fitted v [m]
  double rmse_sigma = 0.0;     ///< RMSE of the fitted sigma_n [Pa] (CNS; 0 for CNL)
  double scale_tau = 0.0, scale_dilation = 0.0, scale_sigma = 0.0;  ///< normalisers (SI)
};

struct ParameterOutcome {
  FitParameter spec;     ///< name, bounds, start (SI)
  double value = 0.0;    ///< fitted (SI)
  double std_dev = 0.0;  ///< standard deviation (SI), +inf if unidentifiable
};

struct LabOutcome {
  LabTarget target;
  double start_value = 0.0;   ///< start model's angle [rad]
  double fitted_value = 0.0;  ///< fitted model's angle [rad]
};

struct PulloutOutcome {
  PulloutTarget target;
  double start_value = 0.0;   ///< start model's value (SI)
  double fitted_value = 0.0;  ///< fitted model's value (SI)
};

struct CalibrationResult {
  std::string commit;  ///< engine commit of this run
  std::string date;    ///< UTC, ISO 8601
  drivers::InterfaceDefinition fitted;
  std::vector<TestOutcome> tests;
  std::vector<ParameterOutcome> parameters;
  std::vector<LabOutcome> lab;
  std::vector<PulloutOutcome> pullout;
  FitResult fit;
  /// fit.retention: dem: the DEM's (s, S_r) and the van Genuchten curve the model was given
  /// (empty points otherwise).
  RetentionFit retention;
  int dem_runs = 0, dem_reused = 0;
  double dem_seconds = 0.0;  ///< wall time of the DEM runs made now [s]
  double fit_seconds = 0.0;  ///< wall time of the fit [s]
};

/// Progress messages ("DEM cnl_34 seed 1: stored (a1b2...)").
using Progress = std::function<void(const std::string&)>;

/// The DEM curves of every test and seed, from the store; the missing ones are run (in `jobs`
/// threads) and stored unless `run_missing` is false, in which case a missing one is a
/// core::InputError naming the test, the seed and the hash. result.dem_* counts are filled.
std::vector<std::vector<DemCurve>> dem_curves(const CalibrationSpec& spec,
                                              const DemTestStore& store, bool run_missing, int jobs,
                                              const Progress& progress,
                                              CalibrationResult* counts = nullptr);

/// The residual vector of a parameter set: per test and curve kind, bins of
/// sqrt(w_test w_curve / N) (model - DEM) / scale (shear stress with compare: shape: the model
/// scaled by DEM/model critical tau first), scale the DEM curve's peak magnitude (with
/// floors 0.05 mm for dilation and 0.1 sigma_n0 for the CNS stress change); then per lab target
/// sqrt(w) (angle - measured)/measured, and per pull-out target sqrt(w) (value - measured)/
/// measured from the case run with the candidate. A model failure counts as a relative error of 1.
std::vector<double> calibration_residuals(const CalibrationSpec& spec,
                                          const std::vector<TestOutcome>& tests,
                                          const drivers::InterfaceDefinition& d);

/// The model the curve fit starts from: spec.start, with fit.retention: dem its retention curve
/// (parameters.swrc and soil.retention) replaced by the one fitted to the DEM's degree of
/// saturation (returned in `retention` when not null).
drivers::InterfaceDefinition fit_start_model(const CalibrationSpec& spec,
                                             const std::vector<std::vector<DemCurve>>& curves,
                                             RetentionFit* retention = nullptr);

/// The whole calibration: curves, fit from spec.fit, fitted model and statistics. Throws
/// core::ComputationError when the DEM or the fit fails.
CalibrationResult run_calibration(const CalibrationSpec& spec, const DemTestStore& store,
                                  bool run_missing, int jobs, const Progress& progress);

/// Test outcomes (DEM curves, binned means, scales, fitted curves and errors) of a given model
/// against already loaded DEM curves: what the validate tests and the report use.
std::vector<TestOutcome> evaluate_tests(const CalibrationSpec& spec,
                                        const std::vector<std::vector<DemCurve>>& curves,
                                        const drivers::InterfaceDefinition& start,
                                        const drivers::InterfaceDefinition& fitted);

}  // namespace aspi::calibration
