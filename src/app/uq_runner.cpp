// Runs one sample of a study: its case built, solved on one rank or a group, its summary kept.
#include "app/uq_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "cases/pipeline_case.hpp"
#include "core/errors.hpp"
#include "core/quantity.hpp"
#include "pipeline/pipeline_analysis.hpp"
#include "report/pipeline_outputs.hpp"

namespace aspi::app {

using cases::PipelineCase;
using cases::read_pipeline_case;
using report::PipelineOutputs;

const std::vector<std::string>& result_columns() {
  static const std::vector<std::string> c = {"max_tensile_strain", "max_compressive_strain",
                                             "max_abs_axial_force_kN", "max_end_displacement_mm",
                                             "max_utilisation"};
  return c;
}

std::vector<double> result_values(const SampleResult& r) {
  return {r.max_tensile_strain, r.max_compressive_strain, r.max_abs_axial_force_kN,
          r.max_end_displacement_mm, r.max_utilisation};
}

std::string sample_record_name(std::size_t i) {
  char name[64];
  std::snprintf(name, sizeof name, "samples/sample_%06zu.json", i);
  return name;
}

namespace {

SampleResult results_of(const nlohmann::json& s) {
  SampleResult r;
  r.max_tensile_strain = std::max(0.0, s.at("max_tensile_axial_strain").get<double>());
  r.max_compressive_strain = std::max(0.0, -s.at("max_compressive_axial_strain").get<double>());
  r.max_abs_axial_force_kN = s.at("max_abs_axial_force_kN").get<double>();
  r.max_end_displacement_mm =
      std::max(std::abs(s.at("max_abs_start_axial_displacement_mm").get<double>()),
               std::abs(s.at("max_abs_end_axial_displacement_mm").get<double>()));
  r.max_utilisation = s.at("strain_checks").at("max_utilisation").get<double>();
  return r;
}

}  // namespace

nlohmann::json run_sample(const UqPlan& plan, std::size_t i, const std::filesystem::path& work_dir,
                          MPI_Comm comm) {
  nlohmann::json record;
  record["sample"] = i;
  std::vector<std::filesystem::path> written;
  const auto start = std::chrono::steady_clock::now();
  try {
    const std::vector<SampleValue> values = plan.values(i);
    nlohmann::json inputs = nlohmann::json::object();
    for (const SampleValue& v : values)
      inputs[v.column] = v.unit.empty() ? v.si : core::in_unit(v.si, v.unit);
    record["inputs"] = inputs;
    const std::string text = plan.case_text(i, values, work_dir, written);
    std::optional<PipelineCase> c;
    try {
      c = read_pipeline_case(io::InputNode::from_string(text, plan.case_file().string()));
    } catch (const core::InputError& e) {
      throw std::runtime_error(std::string("the sample's case is rejected: ") + e.message() +
                               " (key " + e.key() + ")");
    }
    const auto built = std::chrono::steady_clock::now();
    pipeline::PipelineAnalysis analysis(c->setup, comm);
    PipelineOutputs outputs(*c, std::nullopt);
    analysis.set_observer([&outputs](const pipeline::StepRecord& r, const pipeline::Profile& p) {
      outputs.observe(r, p);
    });
    const auto set_up = std::chrono::steady_clock::now();
    analysis.run();
    outputs.finish();
    const auto solved = std::chrono::steady_clock::now();
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    record["ok"] = true;
    if (analysis.rank() == 0) {  // the group's rank 0 holds the gathered results
      const nlohmann::json s = outputs.summary(analysis.history(), wall_s);
      const SampleResult r = results_of(s);
      nlohmann::json res;
      const auto cols = result_columns();
      const auto vals = result_values(r);
      for (std::size_t k = 0; k < cols.size(); ++k) {
        if (!std::isfinite(vals[k])) throw core::ComputationError("", cols[k] + " is not finite");
        res[cols[k]] = vals[k];
      }
      record["results"] = res;
      record["wall_s"] = wall_s;
      // Where the sample's time went (docs/uq.md, "Speed"): reading and building its case,
      // the solver's setup (mesh, matrix, SNES), the load steps.
      auto seconds = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
      record["timing"] = {{"case_s", seconds(start, built)},
                          {"setup_s", seconds(built, set_up)},
                          {"solve_s", seconds(set_up, solved)},
                          {"newton_iterations", s.at("newton_iterations")},
                          {"step_cuts", s.at("step_cuts")}};
    }
  } catch (const std::exception& e) {
    record["ok"] = false;
    record["reason"] = e.what();
  }
  std::error_code ec;
  for (const auto& f : written) std::filesystem::remove(f, ec);
  return record;
}

}  // namespace aspi::app
