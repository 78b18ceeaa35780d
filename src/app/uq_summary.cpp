// The documents of a finished study: samples.csv and summary.json from the stored sample records.
#include "app/uq_summary.hpp"

#include <algorithm>
#include <sstream>

#include "app/uq_runner.hpp"
#include "core/quantity.hpp"
#include "io/json_number.hpp"
#include "uq/sample_statistics.hpp"
#include "uq/sobol_indices.hpp"

namespace aspi::app {

std::string uq_samples_csv(const UqPlan& plan, const std::vector<nlohmann::json>& records) {
  const std::vector<std::string> input_columns = plan.columns();
  const bool sobol = plan.study().sensitivity.enabled;
  std::ostringstream o;
  o << "sample,ok";
  if (sobol) o << ",base_row,variant";
  for (const auto& c : input_columns) o << ',' << c;
  for (const auto& c : result_columns()) o << ',' << c;
  o << '\n';
  for (const nlohmann::json& r : records) {
    const bool ok = r.value("ok", false);
    const std::size_t run = r.at("sample").get<std::size_t>();
    o << run << ',' << (ok ? 1 : 0);
    if (sobol) {
      const auto [row, variant] = plan.row_and_variant(run);
      o << ',' << row << ',' << variant;
    }
    for (const auto& c : input_columns) {
      o << ',';
      if (r.contains("inputs") && r["inputs"].contains(c))
        o << core::format_number(r["inputs"][c].get<double>(), 10);
    }
    for (const auto& c : result_columns()) {
      o << ',';
      if (ok) o << core::format_number(r["results"][c].get<double>(), 10);
    }
    o << '\n';
  }
  return o.str();
}

namespace {

nlohmann::json proportion_json(std::size_t k, std::size_t n, double confidence) {
  nlohmann::json j;
  const uq::Proportion w = uq::wilson_interval(k, n, confidence);
  const uq::Proportion c = uq::clopper_pearson_interval(k, n, confidence);
  j["count"] = k;
  j["of"] = n;
  io::put_number(j, "probability", w.estimate);
  io::put_number(j, "wilson_low", w.low);
  io::put_number(j, "wilson_high", w.high);
  io::put_number(j, "clopper_pearson_low", c.low);
  io::put_number(j, "clopper_pearson_high", c.high);
  return j;
}

}  // namespace

namespace {

double governing_strain(const nlohmann::json& r) {
  return std::max(r["results"]["max_tensile_strain"].get<double>(),
                  r["results"]["max_compressive_strain"].get<double>());
}

/// Sobol indices over the base rows whose runs all finished.
nlohmann::json sensitivity_json(const UqPlan& plan, const std::vector<nlohmann::json>& records) {
  const std::vector<std::string> groups = plan.groups();
  const std::size_t k = groups.size(), stride = k + 2;
  uq::SobolDesignOutputs o;
  o.f_AB.resize(k);
  std::size_t dropped = 0;
  for (std::size_t r = 0; r < plan.samples(); ++r) {
    bool ok = true;
    for (std::size_t v = 0; v < stride; ++v) ok = ok && records[r * stride + v].value("ok", false);
    if (!ok) {
      ++dropped;
      continue;
    }
    o.f_A.push_back(governing_strain(records[r * stride]));
    o.f_B.push_back(governing_strain(records[r * stride + 1]));
    for (std::size_t g = 0; g < k; ++g)
      o.f_AB[g].push_back(governing_strain(records[r * stride + 2 + g]));
  }
  nlohmann::json j;
  j["quantity"] = "governing_strain";
  j["base_rows"] = o.f_A.size();
  j["base_rows_dropped"] = dropped;
  j["estimators"] = "first order: Saltelli et al. 2010; total: Jansen 1999";
  const double level = plan.study().confidence;
  io::put_number(j, "confidence", level);
  try {
    const std::vector<uq::SobolIndex> s =
        uq::sobol_indices(o, plan.study().sensitivity.resamples, level, plan.study().seed);
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t g = 0; g < k; ++g) {
      nlohmann::json e;
      e["group"] = groups[g];
      io::put_number(e, "first", s[g].first);
      io::put_number(e, "first_low", s[g].first_low);
      io::put_number(e, "first_high", s[g].first_high);
      io::put_number(e, "total", s[g].total);
      io::put_number(e, "total_low", s[g].total_low);
      io::put_number(e, "total_high", s[g].total_high);
      list.push_back(e);
    }
    j["indices"] = list;
  } catch (const std::invalid_argument& e) {
    j["indices"] = nlohmann::json::array();
    j["note"] = e.what();
  }
  return j;
}

}  // namespace

nlohmann::json uq_summary(const UqPlan& plan, const std::vector<nlohmann::json>& all_records) {
  const uq::Study& study = plan.study();
  const std::size_t samples = plan.samples();
  // Distributions over independent samples: with sensitivity, the A and B runs.
  std::vector<nlohmann::json> records;
  for (const nlohmann::json& r : all_records)
    if (plan.row_and_variant(r.at("sample").get<std::size_t>()).second < 2) records.push_back(r);
  nlohmann::json s;
  s["kind"] = "uq_study";  // what `aspi report` recognises the directory by
  s["title"] = study.title;
  s["study"] = study.file.string();
  s["case"] = study.case_file.string();
  s["method"] = uq::sampling_method_name(study.method);
  s["seed"] = study.seed;
  s["samples"] = records.size();
  s["runs"] = all_records.size();
  if (study.sensitivity.enabled) s["base_samples"] = samples;
  io::put_number(s, "confidence", study.confidence);
  std::vector<std::vector<double>> values(result_columns().size());
  nlohmann::json failed = nlohmann::json::array();
  for (const nlohmann::json& r : records) {
    if (!r.value("ok", false)) {
      failed.push_back({{"sample", r.at("sample")}, {"reason", r.value("reason", "")}});
      continue;
    }
    for (std::size_t k = 0; k < values.size(); ++k)
      values[k].push_back(r["results"][result_columns()[k]].get<double>());
  }
  const std::size_t n = values.front().size();
  s["finished"] = n;
  s["failed"] = failed.size();
  s["failed_samples"] = failed;
  if (n == 0) return s;
  nlohmann::json q = nlohmann::json::object();
  for (std::size_t k = 0; k < values.size(); ++k) {
    nlohmann::json j;
    io::put_number(j, "mean", uq::mean(values[k]));
    io::put_number(j, "sd", uq::standard_deviation(values[k]));
    io::put_number(j, "min", uq::quantile(values[k], 0.0));
    io::put_number(j, "p05", uq::quantile(values[k], 0.05));
    io::put_number(j, "p50", uq::quantile(values[k], 0.5));
    io::put_number(j, "p95", uq::quantile(values[k], 0.95));
    io::put_number(j, "p99", uq::quantile(values[k], 0.99));
    io::put_number(j, "max", uq::quantile(values[k], 1.0));
    q[result_columns()[k]] = j;
  }
  s["quantities"] = q;
  nlohmann::json ex = nlohmann::json::array();
  auto exceed = [&](const std::string& quantity, const std::vector<double>& x, double limit) {
    std::size_t k = 0;
    for (double v : x) k += v > limit;
    nlohmann::json j = proportion_json(k, x.size(), study.confidence);
    j["quantity"] = quantity;
    io::put_number(j, "limit", limit);
    ex.push_back(j);
  };
  for (double l : study.limits.tensile_strain) exceed("max_tensile_strain", values[0], l);
  for (double l : study.limits.compressive_strain) exceed("max_compressive_strain", values[1], l);
  exceed("max_utilisation", values[4], 1.0);
  s["exceedance"] = ex;
  if (study.sensitivity.enabled) s["sensitivity"] = sensitivity_json(plan, all_records);
  return s;
}

}  // namespace aspi::app
