// Pipeline case reader, the outputs: `output:` schedules, `strain_limits:` and the cyclic
// criterion; and where an increment sits in the load programme (stage, cycle and run ends).
#include "cases/pipeline_case_outputs.hpp"
#include "cases/pipeline_case_schema.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

#include "core/dimension.hpp"
#include "pipeline/pipeline_analysis.hpp"

namespace aspi::cases {

namespace {

constexpr double kMaxStrain = 0.2;  // 20 %: anything larger is a typo

const char* const kNames[] = {"none", "final", "stage_ends", "cycle_ends", "every_n_steps"};

/// `key` (a schedule) with its companion `key_every`.
OutputSchedule read_schedule(const io::InputNode& n, const std::string& key) {
  OutputSchedule s;
  const std::string every = key + "_every";
  if (n.has(key)) {
    const std::string name = n.choice(key, OutputSchedule::names());
    for (int k = 0; k < 5; ++k)
      if (name == kNames[k]) s.kind = static_cast<OutputSchedule::Kind>(k);
    if (n.has(every) && s.kind != OutputSchedule::Kind::every_n_steps)
      n.fail(every, "is for `" + key + ": every_n_steps`; " + key + " is " + name);
    if (s.kind == OutputSchedule::Kind::every_n_steps && !n.has(every))
      n.fail(key, "every_n_steps needs `" + every + ": N`");
  } else if (n.has(every)) {
    s.kind = OutputSchedule::Kind::every_n_steps;
  }
  if (s.kind == OutputSchedule::Kind::every_n_steps) {
    s.every = pipeline_case_schema().section("output").read_integer(n, every);
  }
  return s;
}

/// A strain: plain m/m or "2 %".
double read_strain(const io::InputNode& n, const std::string& key) {
  std::string text = n.text(key);
  double scale = 1.0;
  while (!text.empty() && text.back() == ' ') text.pop_back();
  if (!text.empty() && text.back() == '%') {
    text.pop_back();
    scale = 0.01;
  }
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  while (end && *end == ' ') ++end;
  if (end == begin || *end != '\0' || !std::isfinite(v))
    n.fail(key, "a strain is a plain number in m/m (0.02) or a percentage (2 %); got '" +
                    n.text(key) + "'");
  const double strain = v * scale;
  if (!(strain > 0.0) || strain > kMaxStrain)
    n.fail(key, "must be in (0, 20 %]; got " + n.text(key));
  return strain;
}

}  // namespace

const std::vector<std::string>& OutputSchedule::names() {
  static const std::vector<std::string> names(std::begin(kNames), std::end(kNames));
  return names;
}

PipelineOutputOptions read_pipeline_outputs(const io::InputNode& root) {
  PipelineOutputOptions o;
  if (const auto out = root.find("output")) {
    const io::InputSection& section = pipeline_case_schema().section("output");
    section.expect_keys(*out);
    o.profiles = read_schedule(*out, "profiles");
    o.vtu = read_schedule(*out, "vtu");
    o.cyclic.ratio = section.read_or(*out, "ratcheting_ratio", o.cyclic.ratio);
    o.cyclic.floor = section.read_or(*out, "ratcheting_floor", o.cyclic.floor);
  }
  if (const auto lim = root.find("strain_limits")) {
    const io::InputSection& section = pipeline_case_schema().section("strain_limits");
    section.expect_keys(*lim);
    if (lim->has("tensile")) o.strain_limits.tensile = read_strain(*lim, "tensile");
    if (lim->has("compressive") && lim->text("compressive") != "csa_z662")
      o.strain_limits.compressive = read_strain(*lim, "compressive");
    if (lim->has("yield_strength"))
      o.strain_limits.yield_strength = section.read(*lim, "yield_strength");
  }
  return o;
}

StepPlace step_place(const pipeline::StepRecord& r,
                     const std::vector<pipeline::LoadStage>& stages) {
  StepPlace p;
  p.cycle = r.cycle;
  p.stage_end = r.lambda >= 1.0 - 1e-9;
  if (!p.stage_end) return p;
  const std::size_t next = static_cast<std::size_t>(r.stage) + 1;
  p.final_step = next >= stages.size();
  p.cycle_end = r.cycle > 0 && (p.final_step || stages[next].cycle != r.cycle);
  return p;
}

bool output_due(const OutputSchedule& schedule, int step, const StepPlace& place) {
  switch (schedule.kind) {
    case OutputSchedule::Kind::none:
      return false;
    case OutputSchedule::Kind::final_step:
      return place.final_step;
    case OutputSchedule::Kind::stage_ends:
      return place.stage_end;
    case OutputSchedule::Kind::cycle_ends:
      return place.cycle_end || (place.stage_end && place.cycle == 0) || place.final_step;
    case OutputSchedule::Kind::every_n_steps:
      return step % schedule.every == 0 || place.final_step;
  }
  return false;
}

}  // namespace aspi::cases
