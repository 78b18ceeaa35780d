// One calibration: gets the DEM curves (store or run), fits the model, collects fit statistics.
#include "calibration/calibration_run.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <exception>
#include <mutex>
#include <thread>

#include "calibration/model_parameters.hpp"
#include "core/errors.hpp"

namespace aspi::calibration {

namespace {

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

double max_abs(const std::vector<double>& v, double offset = 0.0) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x - offset));
  return m;
}

double rmse(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s / static_cast<double>(a.size()));
}

void set_scales(TestOutcome& o) {
  o.scale_tau = std::max(max_abs(o.dem_mean.tau), 1e-3 * o.test.sigma_n);
  o.scale_dilation = std::max(max_abs(o.dem_mean.dilation), 0.05e-3);
  o.scale_sigma = std::max(max_abs(o.dem_mean.sigma_n, o.test.sigma_n), 0.1 * o.test.sigma_n);
}

void fill_errors(TestOutcome& o) {
  o.fitted_metrics = curve_metrics(o.fitted);
  o.rmse_tau = rmse(o.fitted.tau, o.dem_mean.tau);
  o.rmse_dilation = rmse(o.fitted.dilation, o.dem_mean.dilation);
  o.rmse_sigma = o.test.cns ? rmse(o.fitted.sigma_n, o.dem_mean.sigma_n) : 0.0;
}

}  // namespace

std::vector<std::vector<DemCurve>> dem_curves(const CalibrationSpec& spec,
                                              const DemTestStore& store, bool run_missing, int jobs,
                                              const Progress& progress, CalibrationResult* counts) {
  struct Job {
    std::size_t test, seed;
    dem::DirectShearSpec input;
    std::string label, hash;
  };
  std::vector<std::vector<DemCurve>> out(spec.tests.size());
  std::vector<Job> missing;
  for (std::size_t t = 0; t < spec.tests.size(); ++t) {
    out[t].resize(spec.dem.seeds.size());
    for (std::size_t s = 0; s < spec.dem.seeds.size(); ++s) {
      Job j{t, s, dem_spec_of(spec, spec.tests[t], spec.dem.seeds[s]),
            spec.tests[t].name + " seed " + std::to_string(spec.dem.seeds[s]), ""};
      j.hash = content_hash(canonical_inputs(j.input, spec.dem.history_every));
      if (store.has(j.hash)) {
        out[t][s] = store.load(j.hash);
        if (counts) ++counts->dem_reused;
        if (progress) progress("DEM " + j.label + ": stored (" + j.hash + ")");
      } else if (!run_missing) {
        throw core::InputError({spec.file.string(), 0, 0}, "tests",
                               "DEM " + j.label + " is not in the store " + store.root().string() +
                                   " (hash " + j.hash + "); run `aspi calibrate` to make it");
      } else {
        missing.push_back(j);
      }
    }
  }
  if (missing.empty()) return out;
  if (progress)
    progress("running " + std::to_string(missing.size()) + " DEM test(s) in " +
             std::to_string(std::max(1, jobs)) + " thread(s)");
  const auto t0 = std::chrono::steady_clock::now();
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::exception_ptr failure;
  auto worker = [&]() {
    for (std::size_t k = next++; k < missing.size(); k = next++) {
      const Job& j = missing[k];
      try {
        DemCurve c = store.run_and_store(j.input, spec.dem.history_every, j.label);
        std::lock_guard<std::mutex> lock(mutex);
        if (progress) {
          char buf[64];
          std::snprintf(buf, sizeof buf, "%.1f s", c.wall_seconds);
          progress("DEM " + j.label + ": ran in " + buf + " (" + c.hash + ")");
        }
        out[j.test][j.seed] = std::move(c);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int i = 0; i < std::max(1, jobs); ++i) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);
  if (counts) {
    counts->dem_runs += static_cast<int>(missing.size());
    counts->dem_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return out;
}

std::vector<double> calibration_residuals(const CalibrationSpec& spec,
                                          const std::vector<TestOutcome>& tests,
                                          const drivers::InterfaceDefinition& d) {
  const FitSettings& f = spec.fit;
  std::vector<double> r;
  const double n = static_cast<double>(f.points);
  for (const TestOutcome& o : tests) {
    const double wt = o.test.weight;
    const double w_tau = std::sqrt(wt * f.shear_stress.weight / n);
    const double w_v = std::sqrt(wt * f.dilation.weight / n);
    const double w_s = o.test.cns ? std::sqrt(wt * f.normal_stress.weight / n) : 0.0;
    ShearCurve m;
    bool ok = true;
    try {
      m = model_curve(d, o.test, f.points, f.model_step);
    } catch (const std::exception&) {
      ok = false;
    }
    double level = 1.0;  // compare: shape scales the model to the DEM's critical tau
    if (ok && f.shear_stress.shape_only) {
      const double own = curve_metrics(m).critical_tau;
      level = own > 0.0 ? o.dem_metrics.critical_tau / own : 1.0;
    }
    for (int k = 0; k < f.points; ++k) {
      r.push_back(ok ? w_tau * (level * m.tau[k] - o.dem_mean.tau[k]) / o.scale_tau : w_tau);
      r.push_back(ok ? w_v * (m.dilation[k] - o.dem_mean.dilation[k]) / o.scale_dilation : w_v);
      if (o.test.cns)
        r.push_back(ok ? w_s * (m.sigma_n[k] - o.dem_mean.sigma_n[k]) / o.scale_sigma : w_s);
    }
  }
  for (const LabTarget& l : f.lab_targets) {
    const double w = std::sqrt(l.weight);
    try {
      const FrictionAngles a = model_friction_angles(d, l.sigma_n, f.model_step);
      const double v = l.quantity == "peak_friction_angle" ? a.peak : a.critical;
      r.push_back(w * (v - l.value) / l.value);
    } catch (const std::exception&) {
      r.push_back(w);
    }
  }
  for (const PulloutTarget& t : f.pullout_targets) {
    const double w = std::sqrt(t.weight);
    try {
      r.push_back(w * (model_pullout_value(t, d) - t.value) / t.value);
    } catch (const std::exception&) {
      r.push_back(w);
    }
  }
  return r;
}

std::vector<TestOutcome> evaluate_tests(const CalibrationSpec& spec,
                                        const std::vector<std::vector<DemCurve>>& curves,
                                        const drivers::InterfaceDefinition& start,
                                        const drivers::InterfaceDefinition& fitted) {
  std::vector<TestOutcome> tests;
  for (std::size_t t = 0; t < spec.tests.size(); ++t) {
    TestOutcome o;
    o.test = model_scale(spec.tests[t], spec.dem.length_scale);
    o.dem = curves[t];
    o.dem_mean = dem_mean_curve(o.dem, o.test, spec.fit.points, spec.dem.length_scale);
    o.dem_metrics = curve_metrics(o.dem_mean);
    set_scales(o);
    try {
      o.start_model = model_curve(start, o.test, spec.fit.points, spec.fit.model_step);
      o.fitted = model_curve(fitted, o.test, spec.fit.points, spec.fit.model_step);
    } catch (const std::exception& e) {
      throw core::ComputationError("model direct shear " + o.test.name, e.what());
    }
    fill_errors(o);
    tests.push_back(std::move(o));
  }
  return tests;
}

drivers::InterfaceDefinition fit_start_model(const CalibrationSpec& spec,
                                             const std::vector<std::vector<DemCurve>>& curves,
                                             RetentionFit* retention) {
  drivers::InterfaceDefinition d = spec.start;
  if (spec.fit.retention != "dem") return d;
  const RetentionFit r = fit_retention(dem_saturation(spec, curves));
  d.parameters.swrc = r.curve;
  d.soil.retention = r.curve;
  if (retention) *retention = r;
  return d;
}

CalibrationResult run_calibration(const CalibrationSpec& spec, const DemTestStore& store,
                                  bool run_missing, int jobs, const Progress& progress) {
  CalibrationResult result;
  result.commit = store.commit();
  result.date = utc_now();
  const std::vector<std::vector<DemCurve>> curves =
      dem_curves(spec, store, run_missing, jobs, progress, &result);
  const drivers::InterfaceDefinition start = fit_start_model(spec, curves, &result.retention);
  if (progress && !result.retention.points.empty()) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "retention fitted to the DEM's S_r at %zu suctions: a %.4g 1/kPa, n %.4g, m "
                  "%.4g (RMS of ln S_r %.3g)",
                  result.retention.points.size(), result.retention.curve.a * 1e3,
                  result.retention.curve.n, result.retention.curve.m, result.retention.rms_log);
    progress(buf);
  }
  const std::vector<TestOutcome> tests = evaluate_tests(spec, curves, start, start);

  std::vector<BoundedParameter> bounded;
  for (const FitParameter& q : spec.fit.parameters)
    bounded.push_back({q.name, q.start, q.lo, q.hi});
  auto with = [&](const std::vector<double>& x) {
    drivers::InterfaceDefinition d = start;
    for (std::size_t j = 0; j < x.size(); ++j) set_parameter(d, bounded[j].name, x[j]);
    return d;
  };
  const std::size_t n = calibration_residuals(spec, tests, start).size();
  const ResidualFunction fn = [&](const std::vector<double>& x) {
    const drivers::InterfaceDefinition d = with(x);
    try {
      d.parameters.validate();
    } catch (const std::invalid_argument&) {
      return std::vector<double>(n, 1.0);
    }
    return calibration_residuals(spec, tests, d);
  };
  FitOptions options;
  options.starts = spec.fit.starts;
  options.max_iterations = spec.fit.max_iterations;
  if (progress) {
    progress("fitting " + std::to_string(bounded.size()) + " parameters to " + std::to_string(n) +
             " residuals from " + std::to_string(options.starts) + " start(s)");
    for (const BoundedParameter& q : bounded) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "  %-14s first start %.6g, start model's %.6g %s",
                    q.name.c_str(), to_display_unit(q.name, q.start),
                    to_display_unit(q.name, get_parameter(start, q.name)),
                    parameter_unit(q.name).c_str());
      progress(buf);
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  result.fit = fit_least_squares(fn, bounded, options);
  result.fit_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (progress)
    for (std::size_t k = 0; k < result.fit.starts.size(); ++k) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "start %zu: cost %.5g after %d iterations (%s)", k + 1,
                    result.fit.starts[k].cost, result.fit.starts[k].iterations,
                    result.fit.starts[k].status.c_str());
      progress(buf);
    }
  result.fitted = with(result.fit.x);
  try {
    result.fitted.parameters.validate();
    // delta_peak of the written model: the fitted model's own CNL peak at 34 kPa (informative;
    // the model uses n_b, not delta_peak).
    result.fitted.delta_peak = model_friction_angles(result.fitted, 34e3, spec.fit.model_step).peak;
  } catch (const std::exception& e) {
    throw core::ComputationError("calibration fit", std::string("fitted model fails: ") + e.what());
  }
  result.tests = evaluate_tests(spec, curves, start, result.fitted);
  for (std::size_t j = 0; j < bounded.size(); ++j)
    result.parameters.push_back({spec.fit.parameters[j], result.fit.x[j], result.fit.std_dev[j]});
  for (const LabTarget& l : spec.fit.lab_targets) {
    const FrictionAngles a = model_friction_angles(start, l.sigma_n, spec.fit.model_step);
    const FrictionAngles b = model_friction_angles(result.fitted, l.sigma_n, spec.fit.model_step);
    const bool peak = l.quantity == "peak_friction_angle";
    result.lab.push_back({l, peak ? a.peak : a.critical, peak ? b.peak : b.critical});
  }
  for (const PulloutTarget& t : spec.fit.pullout_targets) {
    try {
      result.pullout.push_back(
          {t, model_pullout_value(t, start), model_pullout_value(t, result.fitted)});
    } catch (const std::exception& e) {
      throw core::ComputationError("pull-out target " + t.case_file.filename().string(), e.what());
    }
  }
  return result;
}

}  // namespace aspi::calibration
