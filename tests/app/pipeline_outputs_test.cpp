// Unit tests of app/pipeline_outputs.hpp with synthetic records: summary keys, profiles.csv at
// the chosen steps, VTU files and the PVD, and the checkpoint round trip.
#include "app/pipeline_outputs.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "app/pipeline_synthetic.hpp"

namespace aspi::app {
namespace {

namespace fs = std::filesystem;
using testing::profile;
using testing::record;

/// Pressurise, then two heat-cool cycles; 2 steps per stage.
PipelineCase cycling_case() {
  PipelineCase c;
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
  const PipelineCase c = cycling_case();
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
  const PipelineCase c = cycling_case();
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
  const PipelineCase c = cycling_case();
  PipelineOutputs other(c, std::nullopt);
  other.observe(record(0, 1, 1.0), pipeline::Profile{});
  EXPECT_EQ(other.steps(), 1);
  EXPECT_EQ(other.vtu_files(), 0);

  PipelineCase every = cycling_case();
  every.outputs.vtu.kind = OutputSchedule::Kind::none;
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

}  // namespace
}  // namespace aspi::app
