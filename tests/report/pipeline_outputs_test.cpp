// Unit tests of report/pipeline_outputs.hpp with synthetic records: summary keys, profiles.csv at
// the chosen steps, VTU files and the PVD, and the checkpoint round trip.
#include "report/pipeline_outputs.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/logger.hpp"
#include "pipeline/results/pipeline_synthetic.hpp"

namespace aspi::report {
namespace {

namespace fs = std::filesystem;
using pipeline::results::testing::profile;
using pipeline::results::testing::record;

/// Pressurise, then two heat-cool cycles; 2 steps per stage.
cases::PipelineCase cycling_case() {
  cases::PipelineCase c;
  c.name = "synthetic";
  c.title = "synthetic cycles";
  c.setup.length = 40.0;
  c.setup.elements = 4;
  const char* names[5] = {"pressurise", "heat 1", "cool 1", "heat 2", "cool 2"};
  for (int s = 0; s < 5; ++s) {
    pipeline::LoadStage st;
    st.name = names[s];
    st.steps = 2;
    st.cycle = (s + 1) / 2;
    c.setup.stages.push_back(st);
  }
  c.outputs.strain_limits.tensile = 0.02;
  return c;
}

void feed(PipelineOutputs& o) {
  o.observe(record(0, 1, 0.5), profile(5, 0.0, 0.0, 0.0, 0.0));
  o.observe(record(0, 2, 1.0), profile(5, 0.0, 0.0, 0.0, 0.0));
  for (int k = 1; k <= 2; ++k) {
    const int heat = 2 * k - 1, cool = 2 * k;
    o.observe(record(heat, 1, 0.5, k), profile(5, -1e-4, -1e5, 0.0, 1e-3 * k));
    o.observe(record(heat, 2, 1.0, k), profile(5, -2e-4, -2e5, 0.0, 2e-3 * k, 2, 1e-4));
    o.observe(record(cool, 1, 0.5, k), profile(5, 0.0, 0.0, 0.0, 1.5e-3 * k));
    o.observe(record(cool, 2, 1.0, k), profile(5, 1e-4, 5e4, 0.0, 1e-3 * k));
  }
  o.finish();
}

class PipelineOutputsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("aspi_pipeline_outputs_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(PipelineOutputsTest, SummaryHasEnvelopesChecksAndCycles) {
  const cases::PipelineCase c = cycling_case();
  PipelineOutputs o(c, io::RunDirectory(dir_));
  feed(o);
  const nlohmann::json s = o.summary({}, 1.0);
  for (const char* key :
       {"max_tensile_axial_strain", "max_tensile_axial_strain_chainage_m",
        "max_tensile_axial_strain_step", "max_tensile_axial_strain_cycle",
        "max_compressive_axial_strain", "max_compressive_axial_strain_stage", "max_axial_force_kN",
        "min_axial_force_kN", "max_abs_axial_force_kN", "max_von_mises_stress_MPa",
        "max_bending_strain", "start_axial_displacement_mm", "end_axial_displacement_mm",
        "max_abs_end_axial_displacement_mm", "strain_checks", "cycles", "cyclic_response",
        "walking_per_cycle_mm"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_DOUBLE_EQ(s["max_compressive_axial_strain"].get<double>(), -3e-4);
  EXPECT_EQ(s["max_compressive_axial_strain_step"].get<int>(), 4);
  EXPECT_EQ(s["max_compressive_axial_strain_stage"], "heat 1");
  EXPECT_EQ(s["max_compressive_axial_strain_cycle"].get<int>(), 1);
  EXPECT_DOUBLE_EQ(s["max_von_mises_stress_MPa"].get<double>(), 150.0);
  EXPECT_DOUBLE_EQ(s["end_axial_displacement_mm"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(s["max_abs_end_axial_displacement_mm"].get<double>(), 4.0);
  const nlohmann::json& checks = s["strain_checks"];
  EXPECT_DOUBLE_EQ(checks["tensile_strain_limit"].get<double>(), 0.02);
  EXPECT_DOUBLE_EQ(checks["tensile_utilisation"].get<double>(), 1e-4 / 0.02);
  EXPECT_GT(checks["compressive_strain_limit"].get<double>(), 0.0);
  EXPECT_TRUE(checks["strain_checks_pass"].get<bool>());
  ASSERT_EQ(s["cycles"].size(), 2u);
  EXPECT_DOUBLE_EQ(s["cycles"][1]["end_walking_mm"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(s["walking_per_cycle_mm"].get<double>(), 1.0);
  EXPECT_EQ(s["cyclic_response"], "ratcheting");  // 1 mm in both cycles
}

TEST_F(PipelineOutputsTest, ProfilesAndVtuAtStageEnds) {
  const cases::PipelineCase c = cycling_case();
  PipelineOutputs o(c, io::RunDirectory(dir_));
  feed(o);
  std::istringstream csv(o.profiles_csv());
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("step,stage,cycle,load_factor,chainage_m,", 0), 0u) << header;
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 5 * 5);  // five stage ends, five nodes
  EXPECT_EQ(o.vtu_files(), 5);
  EXPECT_TRUE(fs::exists(dir_ / "vtu" / "step_000002.vtu"));
  EXPECT_TRUE(fs::exists(dir_ / "vtu" / "step_000010.vtu"));
  EXPECT_FALSE(fs::exists(dir_ / "vtu" / "step_000003.vtu"));
  const std::string pvd = o.pvd();
  EXPECT_NE(pvd.find("file=\"vtu/step_000010.vtu\""), std::string::npos);
  std::istringstream env(o.envelopes_csv());
  rows = -1;
  while (std::getline(env, line)) ++rows;
  EXPECT_EQ(rows, 5);
}

TEST_F(PipelineOutputsTest, NothingOnOtherRanksAndCheckpointRoundTrip) {
  const cases::PipelineCase c = cycling_case();
  PipelineOutputs other(c, std::nullopt);
  other.observe(record(0, 1, 1.0), pipeline::Profile{});
  EXPECT_EQ(other.steps(), 1);
  EXPECT_EQ(other.vtu_files(), 0);

  cases::PipelineCase every = cycling_case();
  every.outputs.vtu.kind = cases::OutputSchedule::Kind::none;
  PipelineOutputs a(every, std::nullopt), b(every, std::nullopt);
  a.observe(record(0, 1, 0.5), profile(5, 0.0, 0.0, 0.0, 0.0));
  a.observe(record(0, 2, 1.0), profile(5, 0.0, 0.0, 0.0, 0.0));
  a.observe(record(1, 1, 0.5, 1), profile(5, -1e-4, -1e5, 0.0, 1e-3));
  b.load(a.save());
  for (PipelineOutputs* o : {&a, &b}) {
    o->observe(record(1, 2, 1.0, 1), profile(5, -2e-4, -2e5, 0.0, 2e-3));
    o->finish();
  }
  EXPECT_EQ(b.save(), a.save());
  EXPECT_EQ(b.summary({}, 0.0).dump(), a.summary({}, 0.0).dump());
}

/// The increments of feed() as a list, to be fed in parts.
std::vector<std::pair<pipeline::StepRecord, pipeline::Profile>> steps_of_feed() {
  std::vector<std::pair<pipeline::StepRecord, pipeline::Profile>> v;
  v.push_back({record(0, 1, 0.5), profile(5, 0.0, 0.0, 0.0, 0.0)});
  v.push_back({record(0, 2, 1.0), profile(5, 0.0, 0.0, 0.0, 0.0)});
  for (int k = 1; k <= 2; ++k) {
    const int heat = 2 * k - 1, cool = 2 * k;
    v.push_back({record(heat, 1, 0.5, k), profile(5, -1e-4, -1e5, 0.0, 1e-3 * k)});
    v.push_back({record(heat, 2, 1.0, k), profile(5, -2e-4, -2e5, 0.0, 2e-3 * k, 2, 1e-4)});
    v.push_back({record(cool, 1, 0.5, k), profile(5, 0.0, 0.0, 0.0, 1.5e-3 * k)});
    v.push_back({record(cool, 2, 1.0, k), profile(5, 1e-4, 5e4, 0.0, 1e-3 * k)});
  }
  return v;
}

std::string file_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// profiles.csv is streamed to profiles.csv.part as the chosen steps complete; a run killed after
// its checkpoint (rows of later steps already appended) resumes from the checkpoint's
// accumulators, cuts the part file back and ends with exactly the rows of an uninterrupted run.
TEST_F(PipelineOutputsTest, StreamedProfilesResumeWithoutLostOrRepeatedRows) {
  cases::PipelineCase c = cycling_case();
  c.outputs.profiles.kind = cases::OutputSchedule::Kind::every_n_steps;
  c.outputs.profiles.every = 1;
  const auto steps = steps_of_feed();
  const fs::path ref = dir_ / "reference", run = dir_ / "run";
  {
    PipelineOutputs o(c, io::RunDirectory(ref));
    for (const auto& [r, p] : steps) o.observe(r, p);
    o.finish();
    EXPECT_TRUE(fs::exists(ref / "profiles.csv.part"));
    EXPECT_FALSE(fs::exists(ref / "profiles.csv"));
    o.finish_profiles();
  }
  const std::string reference = file_text(ref / "profiles.csv");
  EXPECT_FALSE(fs::exists(ref / "profiles.csv.part"));
  std::istringstream lines(reference);
  std::string line;
  int rows = -1;
  while (std::getline(lines, line)) ++rows;
  EXPECT_EQ(rows, 10 * 5);  // every step, five nodes

  std::string checkpoint;
  {
    PipelineOutputs first(c, io::RunDirectory(run));
    for (std::size_t i = 0; i < 4; ++i) first.observe(steps[i].first, steps[i].second);
    checkpoint = first.save();
    // Two more steps reach the file before the kill, none of them in a checkpoint.
    for (std::size_t i = 4; i < 6; ++i) first.observe(steps[i].first, steps[i].second);
    EXPECT_GT(first.profiles_csv().size(), reference.size() * 5 / 10);
  }
  PipelineOutputs resumed(c, io::RunDirectory(run));
  resumed.load(checkpoint);
  for (std::size_t i = 4; i < steps.size(); ++i) resumed.observe(steps[i].first, steps[i].second);
  resumed.finish();
  resumed.finish_profiles();
  EXPECT_EQ(file_text(run / "profiles.csv"), reference);

  // A resume of the finished run (its part file renamed) continues the finished file.
  PipelineOutputs again(c, io::RunDirectory(run));
  again.load(checkpoint);
  for (std::size_t i = 4; i < steps.size(); ++i) again.observe(steps[i].first, steps[i].second);
  again.finish_profiles();
  EXPECT_EQ(file_text(run / "profiles.csv"), reference);

  // No chosen step: the header alone.
  cases::PipelineCase none = cycling_case();
  none.outputs.profiles.kind = cases::OutputSchedule::Kind::none;
  PipelineOutputs empty(none, io::RunDirectory(dir_ / "none"));
  empty.finish_profiles();
  const std::string header_only = file_text(dir_ / "none" / "profiles.csv");
  EXPECT_EQ(header_only.rfind("step,stage,cycle,", 0), 0u);
  EXPECT_EQ(std::count(header_only.begin(), header_only.end(), '\n'), 1);
}

// The largest element chord rotation goes to summary.json with where and when; beyond the
// moderate-rotation element's 0.3 rad it is a warning, logged once and listed in `warnings`.
TEST_F(PipelineOutputsTest, ChordRotationBeyondTheElementLimitIsAWarning) {
  const cases::PipelineCase c = cycling_case();
  std::ostringstream log;
  core::Logger::set_stream(&log);
  PipelineOutputs o(c, std::nullopt);
  pipeline::Profile p = profile(5, 0.0, 0.0, 0.0, 0.0);
  p.x_element = {5.0, 15.0, 25.0, 35.0};
  p.chord_rotation = {0.01, 0.2, 0.05, 0.0};
  o.observe(record(0, 1, 0.5), p);
  nlohmann::json s = o.summary({}, 0.0);
  EXPECT_DOUBLE_EQ(s["max_element_chord_rotation_rad"].get<double>(), 0.2);
  EXPECT_DOUBLE_EQ(s["max_element_chord_rotation_rad_chainage_m"].get<double>(), 15.0);
  EXPECT_DOUBLE_EQ(s["element_chord_rotation_limit_rad"].get<double>(), 0.3);
  ASSERT_TRUE(s["warnings"].is_array());
  EXPECT_TRUE(s["warnings"].empty());
  EXPECT_EQ(log.str().find("chord rotation"), std::string::npos);
  p.chord_rotation = {0.01, 0.2, 0.35, 0.31};
  o.observe(record(0, 2, 1.0), p);
  o.observe(record(1, 1, 0.5, 1), p);  // logged once
  s = o.summary({}, 0.0);
  core::Logger::set_stream(nullptr);
  EXPECT_DOUBLE_EQ(s["max_element_chord_rotation_rad"].get<double>(), 0.35);
  EXPECT_DOUBLE_EQ(s["max_element_chord_rotation_rad_chainage_m"].get<double>(), 25.0);
  EXPECT_EQ(s["max_element_chord_rotation_rad_step"].get<int>(), 2);
  ASSERT_EQ(s["warnings"].size(), 1u);
  const std::string w = s["warnings"][0].get<std::string>();
  EXPECT_NE(w.find("0.35 rad"), std::string::npos) << w;
  EXPECT_NE(w.find("0.3 rad"), std::string::npos) << w;
  const std::string text = log.str();
  EXPECT_NE(text.find("0.35 rad"), std::string::npos) << text;
  EXPECT_EQ(text.find("chord rotation"), text.rfind("chord rotation")) << text;
  // The warning survives a checkpoint.
  PipelineOutputs b(c, std::nullopt);
  b.load(o.save());
  EXPECT_EQ(b.summary({}, 0.0)["warnings"], s["warnings"]);
}

// Support reactions of the final state, and the interface state as VTU point data where the
// axial law is the interface model (0 with interface_law 0 elsewhere).
TEST_F(PipelineOutputsTest, ReactionsInTheSummaryAndInterfaceStateInTheVtu) {
  const cases::PipelineCase c = cycling_case();
  PipelineOutputs o(c, io::RunDirectory(dir_));
  pipeline::Profile p = profile(5, 0.0, 0.0, 0.0, 0.0);
  p.reaction_start = {1.5e3, 0, 0, 2e3, 0, 0};
  p.reaction_end = {-4e3, 0, 0, 0, 0, 0};
  const double nan = std::nan("");
  p.interface_shear_stress = {-12e3, -6e3, nan, nan, nan};
  p.interface_contact_pressure = {31e3, 30e3, nan, nan, nan};
  p.interface_void_ratio = {0.61, 0.6, nan, nan, nan};
  p.interface_plastic_slip = {2e-3, 1e-3, nan, nan, nan};
  p.interface_settlement = {1e-4, 1e-4, nan, nan, nan};
  o.observe(record(0, 1, 0.5), p);
  o.observe(record(0, 2, 1.0), p);  // a stage end: VTU written
  const nlohmann::json s = o.summary({}, 0.0);
  EXPECT_DOUBLE_EQ(s["end_reactions"]["start_force_x_kN"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(s["end_reactions"]["start_moment_x_kN_m"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(s["end_reactions"]["end_force_x_kN"].get<double>(), -4.0);
  EXPECT_DOUBLE_EQ(s["end_reactions"]["end_force_y_kN"].get<double>(), 0.0);
  const std::string vtu = file_text(dir_ / "vtu" / "step_000002.vtu");
  for (const char* name :
       {"interface_law", "interface_shear_stress_kPa", "interface_contact_pressure_kPa",
        "interface_void_ratio", "interface_plastic_slip_mm", "interface_settlement_mm",
        "chord_rotation_rad"})
    EXPECT_NE(vtu.find(std::string("Name=\"") + name + "\""), std::string::npos) << name;
  const auto at = vtu.find("Name=\"interface_shear_stress_kPa\"");
  const std::string values = vtu.substr(vtu.find('>', at) + 1, 60);
  EXPECT_NE(values.find("-12 -6 0 0 0"), std::string::npos) << values;
  const auto law = vtu.find("Name=\"interface_law\"");
  EXPECT_NE(vtu.substr(vtu.find('>', law) + 1, 60).find("1 1 0 0 0"), std::string::npos);
}

}  // namespace
}  // namespace aspi::report
