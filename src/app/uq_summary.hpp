// The documents of a finished study: samples.csv and summary.json from the stored sample records.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "cases/uq_plan.hpp"

namespace aspi::app {

using cases::UqPlan;  // the study reader lives in src/cases

/// samples.csv: one row per run (sample, ok, with sensitivity its base_row and variant, the
/// inputs in their units, the results; a failed run's results empty). `records` in run order.
std::string uq_samples_csv(const UqPlan& plan, const std::vector<nlohmann::json>& records);

/// summary.json: counts (samples, finished, failed with each reason), per result quantity the
/// mean, standard deviation, min, max and quantiles 5/50/95/99 %, and per strain limit the
/// probability of exceeding it over the finished samples with Wilson and Clopper-Pearson
/// intervals at the study's confidence, and P(utilisation > 1). With sensitivity these are over
/// the A and B runs (2N independent samples), and `sensitivity` holds per input group the first
/// and total Sobol indices of the governing strain (the larger of the tensile and compressive
/// maxima) with bootstrap intervals, over the base rows whose k + 2 runs all finished.
nlohmann::json uq_summary(const UqPlan& plan, const std::vector<nlohmann::json>& records);

}  // namespace aspi::app
