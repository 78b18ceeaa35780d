// `mpirun -n 2 aspi run CASE` gives the one-rank results (1e-8 relative on summary.json).
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "process/summary_compare.hpp"

namespace {

namespace fs = std::filesystem;

/// A 300 m hot pipeline with the interface axial law near one end and ALA springs elsewhere,
/// shifted sideways by a step at the boundary of two different covers (so that every maximum
/// of the summary has one location): two ranks split the pipe near the step.
const char* kCase = R"(kind: pipeline
title: rank equivalence, 300 m hot pipeline, two soil zones
pipe: {diameter: 323.9 mm, wall_thickness: 9.5 mm, youngs_modulus: 207 GPa,
       poisson_ratio: 0.3, thermal_expansion: 11.7e-6 1/K, density: 7850 kg/m^3}
length: 300 m
element_size: 3 m
soil_zones:
  - from: 0 m
    cover: 1.2 m
    unit_weight: 17 kN/m^3
    friction_angle: 39.6 deg
    axial: {law: interface, model: MODEL}
    lateral: {law: ala_bilinear}
    vertical: {law: ala_bilinear}
  - from: 60 m
    cover: 1.2 m
    unit_weight: 18 kN/m^3
    friction_angle: 36 deg
    axial: {law: ala_bilinear, coating: fusion_bonded_epoxy, slip_displacement: 3 mm}
    lateral: {law: ala_bilinear}
    vertical: {law: ala_bilinear}
  - from: 151 m
    cover: 1.6 m
    unit_weight: 20 kN/m^3
    friction_angle: 38 deg
    axial: {law: ala_bilinear, coating: fusion_bonded_epoxy, slip_displacement: 3 mm}
    lateral: {law: ala_bilinear}
    vertical: {law: ala_bilinear}
loads:
  ground_movement: {type: transverse_step, chainage: 151 m, direction: lateral,
                    displacement: 0.05 m}
  stages:
    - {name: pressurise, pressure: 10 MPa, steps: 2}
    - {name: heat, temperature_change: 40 K, steps: 4}
    - {name: shift, ground_factor: 1, steps: 2}
)";

/// Runs `case_text` on one and on two ranks (in a folder named after `tag`) and compares the
/// summaries.
void expect_ranks_agree(std::string text, const std::string& tag) {
  const fs::path dir =
      fs::temp_directory_path() / ("aspi_ranks_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  text.replace(text.find("MODEL"), 5, ASPI_SOURCE_DIR "/models/interfaces/fujian_sand_rough.yaml");
  std::ofstream(dir / "case.yaml") << text;
  const std::string aspi = ASPI_BINARY_DIR "/aspi";
  const std::string case_file = (dir / "case.yaml").string();
  ASSERT_EQ(std::system(
                (aspi + " run " + case_file + " --out " + (dir / "one").string() + " -q").c_str()),
            0);
  // As root OpenMPI needs its two consent variables; --oversubscribe keeps 2 ranks working on
  // any core count.
  const std::string mpirun = std::string("OMPI_ALLOW_RUN_AS_ROOT=1 ") +
                             "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " ASPI_MPIEXEC
                             " -n 2 --oversubscribe ";
  ASSERT_EQ(
      std::system((mpirun + aspi + " run " + case_file + " --out " + (dir / "two").string() + " -q")
                      .c_str()),
      0);
  nlohmann::json one, two;
  std::ifstream(dir / "one" / "summary.json") >> one;
  std::ifstream(dir / "two" / "summary.json") >> two;
  int compared = 0;
  aspi::test::expect_same_summary(one, two, "summary", compared);
  EXPECT_GT(compared, 10);
  fs::remove_all(dir);
}

TEST(PipelineRanks, TwoRanksGiveTheOneRankSummary) { expect_ranks_agree(kCase, "fixed_frame"); }

// The corotational element: its ghost elements are computed on both ranks from the same dofs.
TEST(PipelineRanks, TwoRanksGiveTheOneRankSummaryCorotational) {
  std::string text = kCase;
  const std::string mesh = "element_size: 3 m\n";
  text.replace(text.find(mesh), mesh.size(), mesh + "geometry: corotational\n");
  expect_ranks_agree(text, "corotational");
}

}  // namespace
