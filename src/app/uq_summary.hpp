// The documents of a finished study: samples.csv and summary.json from the stored sample records.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "uq/study.hpp"

namespace aspi::app {

/// samples.csv: one row per sample (sample, ok, the inputs in their units, the results; a failed
/// sample's results empty). `records` in sample order.
std::string uq_samples_csv(const std::vector<std::string>& input_columns,
                           const std::vector<nlohmann::json>& records);

/// summary.json: counts (samples, finished, failed with each reason), per result quantity the
/// mean, standard deviation, min, max and quantiles 5/50/95/99 %, and per strain limit the
/// probability of exceeding it over the finished samples with Wilson and Clopper-Pearson
/// intervals at the study's confidence, and P(utilisation > 1).
nlohmann::json uq_summary(const uq::Study& study, std::size_t samples,
                          const std::vector<nlohmann::json>& records);

}  // namespace aspi::app
