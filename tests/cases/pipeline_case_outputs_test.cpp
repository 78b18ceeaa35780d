// Unit tests of cases/pipeline_case_outputs.hpp: the `output:` and `strain_limits:` keys and where
// an increment sits in the load programme.
#include "cases/pipeline_case_outputs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "pipeline/pipeline_analysis.hpp"

namespace aspi::cases {
namespace {

cases::PipelineOutputOptions read(const std::string& yaml) {
  return cases::read_pipeline_outputs(io::InputNode::from_string(yaml, "outputs.yaml"));
}

std::string error_key(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const core::InputError& e) {
    return e.key();
  }
  return "(no error)";
}

TEST(PipelineCaseOutputs, DefaultsAreStageEndsAndCsa) {
  const cases::PipelineOutputOptions o = read("kind: pipeline\n");
  EXPECT_EQ(o.profiles.kind, cases::OutputSchedule::Kind::stage_ends);
  EXPECT_EQ(o.vtu.kind, cases::OutputSchedule::Kind::stage_ends);
  EXPECT_TRUE(std::isnan(o.strain_limits.tensile));
  EXPECT_TRUE(o.strain_limits.csa_compressive());
  EXPECT_DOUBLE_EQ(o.cyclic.ratio, 0.05);
  EXPECT_DOUBLE_EQ(o.cyclic.floor, 1e-5);
}

TEST(PipelineCaseOutputs, SchedulesLimitsAndCriterion) {
  const cases::PipelineOutputOptions o = read(
      "output: {profiles: cycle_ends, vtu_every: 10, ratcheting_ratio: 0.1, "
      "ratcheting_floor: 0.05 mm}\n"
      "strain_limits: {tensile: 2.5 %, compressive: 0.008, yield_strength: 415 MPa}\n");
  EXPECT_EQ(o.profiles.kind, cases::OutputSchedule::Kind::cycle_ends);
  EXPECT_EQ(o.vtu.kind, cases::OutputSchedule::Kind::every_n_steps);
  EXPECT_EQ(o.vtu.every, 10);
  EXPECT_DOUBLE_EQ(o.cyclic.ratio, 0.1);
  EXPECT_DOUBLE_EQ(o.cyclic.floor, 5e-5);
  EXPECT_DOUBLE_EQ(o.strain_limits.tensile, 0.025);
  EXPECT_DOUBLE_EQ(o.strain_limits.compressive, 0.008);
  EXPECT_FALSE(o.strain_limits.csa_compressive());
  EXPECT_DOUBLE_EQ(o.strain_limits.yield_strength, 415e6);
  EXPECT_TRUE(read("strain_limits: {compressive: csa_z662}\n").strain_limits.csa_compressive());
}

TEST(PipelineCaseOutputs, BadValuesAreLocatedAtTheirKey) {
  EXPECT_EQ(error_key("output: {profiles: every_step}\n"), "output.profiles");
  EXPECT_EQ(error_key("output: {profiles: every_n_steps}\n"), "output.profiles");
  EXPECT_EQ(error_key("output: {vtu: stage_ends, vtu_every: 3}\n"), "output.vtu_every");
  EXPECT_EQ(error_key("output: {vtu_every: 0}\n"), "output.vtu_every");
  EXPECT_EQ(error_key("output: {vtus: none}\n"), "output.vtus");
  EXPECT_EQ(error_key("strain_limits: {tensile: 2 mm}\n"), "strain_limits.tensile");
  EXPECT_EQ(error_key("strain_limits: {tensile: 30 %}\n"), "strain_limits.tensile");
  EXPECT_EQ(error_key("strain_limits: {compressive: -0.01}\n"), "strain_limits.compressive");
}

TEST(PipelineCaseOutputs, StepPlacesAndSchedules) {
  std::vector<pipeline::LoadStage> stages(4);
  stages[1].cycle = 1;
  stages[2].cycle = 1;
  stages[3].cycle = 2;
  pipeline::StepRecord r;
  r.stage = 1;
  r.cycle = 1;
  r.lambda = 0.5;
  cases::StepPlace p = cases::step_place(r, stages);
  EXPECT_FALSE(p.stage_end);
  r.lambda = 1.0;
  p = cases::step_place(r, stages);
  EXPECT_TRUE(p.stage_end);
  EXPECT_FALSE(p.cycle_end);  // stage 2 continues cycle 1
  r.stage = 2;
  p = cases::step_place(r, stages);
  EXPECT_TRUE(p.cycle_end);
  EXPECT_FALSE(p.final_step);
  r.stage = 3;
  r.cycle = 2;
  EXPECT_TRUE(cases::step_place(r, stages).final_step);

  cases::OutputSchedule every{cases::OutputSchedule::Kind::every_n_steps, 5};
  EXPECT_TRUE(cases::output_due(every, 10, cases::StepPlace{}));
  EXPECT_FALSE(cases::output_due(every, 11, cases::StepPlace{}));
  cases::StepPlace last;
  last.stage_end = last.final_step = true;
  EXPECT_TRUE(cases::output_due(every, 11, last));
  EXPECT_FALSE(
      cases::output_due(cases::OutputSchedule{cases::OutputSchedule::Kind::none, 1}, 11, last));
  cases::StepPlace outside;  // end of a stage outside cycles
  outside.stage_end = true;
  EXPECT_TRUE(cases::output_due(cases::OutputSchedule{cases::OutputSchedule::Kind::cycle_ends, 1},
                                3, outside));
  outside.cycle = 1;
  EXPECT_FALSE(cases::output_due(cases::OutputSchedule{cases::OutputSchedule::Kind::cycle_ends, 1},
                                 3, outside));
}

}  // namespace
}  // namespace aspi::cases
