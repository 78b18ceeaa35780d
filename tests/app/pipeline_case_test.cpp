// Unit tests of the pipeline case reader and of `aspi run` on a pipeline case: bad input is
// located (file:line:column, key) and exits 2; a short run writes its summary and profiles.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "cases/pipeline_case.hpp"
#include "core/errors.hpp"
#include "core/logger.hpp"
#include "guidelines/ala2001_axial.hpp"
#include "io/input_node.hpp"

namespace aspi::app {
namespace {

namespace fs = std::filesystem;

/// A 100 m pipe on linear springs heated by 30 K in 2 steps: solves in milliseconds.
std::string valid_case(const std::string& length = "100 m",
                       const std::string& diameter = "323.9 mm") {
  return "kind: pipeline\n"
         "title: short heated pipe\n"
         "pipe:\n"
         "  diameter: " +
         diameter +
         "\n"
         "  wall_thickness: 9.5 mm\n"
         "  youngs_modulus: 207 GPa\n"
         "  poisson_ratio: 0.3\n"
         "  thermal_expansion: 11.7e-6 1/K\n"
         "  density: 7850 kg/m^3\n"
         "length: " +
         length +
         "\n"
         "element_size: 10 m\n"
         "soil_zones:\n"
         "  - from: 0 m\n"
         "    cover: 1.2 m\n"
         "    unit_weight: 18 kN/m^3\n"
         "    friction_angle: 36 deg\n"
         "    axial: {law: linear, stiffness: 5 MPa}\n"
         "    lateral: {law: linear, stiffness: 10 MPa}\n"
         "    vertical: {law: ala_bilinear}\n"
         "  - from: 50 m\n"
         "    cover: 1.5 m\n"
         "    unit_weight: 18 kN/m^3\n"
         "    friction_angle: 36 deg\n"
         "    axial: {law: ala_bilinear, coating: fusion_bonded_epoxy, slip_displacement: 3 mm}\n"
         "    lateral: {law: ala_bilinear}\n"
         "    vertical: {law: ala_bilinear}\n"
         "loads:\n"
         "  stages:\n"
         "    - name: heat\n"
         "      temperature_change: 30 K\n"
         "      steps: 2\n";
}

cases::PipelineCase read(const std::string& yaml) {
  return cases::read_pipeline_case(io::InputNode::from_string(yaml, "pipe_case.yaml"));
}

/// The InputError of reading `yaml` (fails the test if there is none).
core::InputError input_error(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const core::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return core::InputError({}, "", "");
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(PipelineCase, BareNumberForADimensionalKeyNamesKeyFileLineAndColumn) {
  const core::InputError e = input_error(valid_case("100 m", "0.3239"));
  EXPECT_EQ(e.key(), "pipe.diameter");
  EXPECT_EQ(e.location().file, "pipe_case.yaml");
  EXPECT_EQ(e.location().line, 4);
  EXPECT_EQ(e.location().column, 13);
  EXPECT_NE(std::string(e.what()).find("pipe_case.yaml:4:13"), std::string::npos) << e.what();
}

TEST(PipelineCase, UnknownKeyIsRejectedWithADidYouMean) {
  const core::InputError e = input_error(replaced(valid_case(), "  density:", "  densty:"));
  EXPECT_NE(std::string(e.what()).find("densty"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("density"), std::string::npos) << e.what();
  EXPECT_EQ(e.location().line, 9);
  const core::InputError z =
      input_error(replaced(valid_case(), "    cover: 1.2 m", "    cover: 1.2 m\n    depth: 1 m"));
  EXPECT_NE(std::string(z.what()).find("depth"), std::string::npos) << z.what();
}

TEST(PipelineCase, NegativeLengthIsRejectedAtTheKey) {
  const core::InputError e = input_error(valid_case("-100 m"));
  EXPECT_EQ(e.key(), "length");
  EXPECT_EQ(e.location().line, 10);
}

TEST(PipelineCase, PetscOptionsAreNamedValuesOrFlags) {
  const cases::PipelineCase c =
      read(valid_case() +
           "petsc_options:\n  snes_rtol: 1e-8\n  snes_linesearch_type: l2\n"
           "  snes_converged_reason:\n");
  using Option = std::pair<std::string, std::string>;
  ASSERT_EQ(c.setup.petsc_options.size(), 3u);
  EXPECT_EQ(c.setup.petsc_options[0], Option("snes_rtol", "1e-8"));
  EXPECT_EQ(c.setup.petsc_options[1], Option("snes_linesearch_type", "l2"));
  EXPECT_EQ(c.setup.petsc_options[2], Option("snes_converged_reason", ""));
  EXPECT_EQ(input_error(valid_case() + "petsc_options:\n  -snes_rtol: 1e-8\n").key(),
            "petsc_options.-snes_rtol");
  EXPECT_EQ(input_error(valid_case() + "petsc_options:\n  snes_rtol: [1, 2]\n").key(),
            "petsc_options.snes_rtol");
  EXPECT_EQ(input_error(valid_case() + "petsc_options: 3\n").key(), "petsc_options");
}

TEST(PipelineCase, ZonesMustStartAtZeroAndIncrease) {
  EXPECT_EQ(input_error(replaced(valid_case(), "from: 0 m", "from: 5 m")).key(),
            "soil_zones[0].from");
  EXPECT_EQ(input_error(replaced(valid_case(), "from: 50 m", "from: 0 m")).key(),
            "soil_zones[1].from");
}

TEST(PipelineCase, GroundMovementMustBeAppliedByAStage) {
  const std::string yaml = replaced(valid_case(), "  stages:\n",
                                    "  ground_movement:\n"
                                    "    type: longitudinal_block\n"
                                    "    start: 40 m\n"
                                    "    length: 80 m\n"
                                    "    displacement: 0.1 m\n"
                                    "  stages:\n");
  EXPECT_EQ(input_error(yaml).key(),
            "loads.ground_movement.length");  // the block ends beyond 100 m
  EXPECT_EQ(input_error(replaced(yaml, "length: 80 m", "length: 20 m")).key(),
            "loads.ground_movement");
}

TEST(PipelineCase, AlaAxialCapacityAndZonesByChainage) {
  const cases::PipelineCase c = read(valid_case());
  EXPECT_EQ(c.setup.elements, 10);
  ASSERT_EQ(c.zones.size(), 2u);
  EXPECT_EQ(c.zones[0].axial_law, "linear");
  const double phi = 36.0 * M_PI / 180.0;
  const double T_u =
      guidelines::ala2001_axial_T({0.3239, 18e3 * 1.5, 1.0 - std::sin(phi), phi, 0.6, 0.0});
  EXPECT_NEAR(c.zones[1].axial_capacity, T_u, 1e-9 * T_u);
  // Linear before 50 m (r = k z), the ALA spring from 50 m on: it caps at T_u.
  std::string why;
  auto before = c.setup.axial(49.0);
  auto after = c.setup.axial(50.0);
  ASSERT_TRUE(before->trial(0.1, why));
  ASSERT_TRUE(after->trial(0.1, why));
  EXPECT_NEAR(before->resistance(), 5e6 * 0.1, 1e-6);
  EXPECT_NEAR(after->resistance(), T_u, 1e-9 * T_u);
}

/// valid_case() with its stages replaced by `loads` (the text after "loads:\n").
std::string with_loads(const std::string& loads) {
  const std::string base = valid_case();
  return base.substr(0, base.find("loads:\n")) + "loads:\n" + loads;
}

TEST(PipelineCase, TzSimple1AxialFromAlaOrGivenTult) {
  std::string yaml = replaced(valid_case(), "axial: {law: linear, stiffness: 5 MPa}",
                              "axial: {law: tz_simple1, type: 2, t_ult: 12 kN/m, z50: 2 mm}");
  yaml = replaced(
      yaml, "axial: {law: ala_bilinear, coating: fusion_bonded_epoxy, slip_displacement: 3 mm}",
      "axial: {law: tz_simple1, type: 1, coating: fusion_bonded_epoxy, z50: 1.5 mm}");
  const cases::PipelineCase c = read(yaml);
  EXPECT_EQ(c.zones[0].axial_law, "tz_simple1");
  EXPECT_DOUBLE_EQ(c.zones[0].axial_capacity, 12e3);
  const double phi = 36.0 * M_PI / 180.0;
  const double T_u =
      guidelines::ala2001_axial_T({0.3239, 18e3 * 1.5, 1.0 - std::sin(phi), phi, 0.6, 0.0});
  EXPECT_NEAR(c.zones[1].axial_capacity, T_u, 1e-9 * T_u);
  std::string why;
  auto spring = c.setup.axial(10.0);
  ASSERT_TRUE(spring->trial(2e-3, why));
  EXPECT_NEAR(spring->resistance(), 6e3, 0.01 * 6e3);  // z50: half of t_ult
  auto far = c.setup.axial(60.0);
  ASSERT_TRUE(far->trial(1.0, why));
  EXPECT_GT(far->resistance(), 0.99 * T_u);
  EXPECT_LT(far->resistance(), T_u);
}

TEST(PipelineCase, TzSimple1BadInputNamesTheKey) {
  const std::string good = "axial: {law: tz_simple1, type: 2, t_ult: 12 kN/m, z50: 2 mm}";
  auto bad = [&](const std::string& axial) {
    return input_error(replaced(valid_case(), "axial: {law: linear, stiffness: 5 MPa}", axial));
  };
  EXPECT_NO_THROW(read(replaced(valid_case(), "axial: {law: linear, stiffness: 5 MPa}", good)));
  EXPECT_EQ(bad("axial: {law: tz_simple1, type: 3, t_ult: 12 kN/m, z50: 2 mm}").key(),
            "soil_zones[0].axial.type");
  EXPECT_EQ(bad("axial: {law: tz_simple1, type: 1, t_ult: 12 kN/m, z50: 2}").key(),
            "soil_zones[0].axial.z50");
  EXPECT_EQ(bad("axial: {law: tz_simple1, type: 1, t_ult: 12 kPa, z50: 2 mm}").key(),
            "soil_zones[0].axial.t_ult");
  EXPECT_EQ(bad("axial: {law: tz_simple1, type: 1, z50: 2 mm}").key(), "soil_zones[0].axial");
  EXPECT_EQ(
      bad("axial: {law: tz_simple1, type: 1, t_ult: 1 kN/m, coating: concrete, z50: 2 mm}").key(),
      "soil_zones[0].axial.coating");
  const core::InputError e = bad("axial: {law: tz_simple1, type: 1, t_ult: 1 kN/m, z_50: 2 mm}");
  EXPECT_NE(std::string(e.what()).find("did you mean 'z50'"), std::string::npos) << e.what();
  EXPECT_EQ(bad("axial: {law: tz_simple, type: 1, t_ult: 1 kN/m, z50: 2 mm}").key(),
            "soil_zones[0].axial.law");
}

TEST(PipelineCase, AlaHyperbolicTransverseSprings) {
  std::string yaml = replaced(valid_case(), "lateral: {law: linear, stiffness: 10 MPa}",
                              "lateral: {law: ala_hyperbolic}");
  yaml = replaced(yaml, "vertical: {law: ala_bilinear}", "vertical: {law: ala_hyperbolic}");
  const cases::PipelineCase c = read(yaml);
  EXPECT_EQ(c.zones[0].lateral_law, "ala_hyperbolic");
  EXPECT_EQ(c.zones[0].vertical_law, "ala_hyperbolic");
  std::string why;
  auto lateral = c.setup.lateral(10.0);
  ASSERT_TRUE(lateral->trial(1.0, why));
  const double P_u = lateral->resistance();
  EXPECT_GT(P_u, 0.0);
  auto again = c.setup.lateral(10.0);
  ASSERT_TRUE(again->trial(0.001, why));
  EXPECT_LT(again->resistance(), P_u);
  auto vertical = c.setup.vertical(10.0);  // uplift above, bearing below: different capacities
  ASSERT_TRUE(vertical->trial(1.0, why));
  const double Q_u = vertical->resistance();
  auto down = c.setup.vertical(10.0);
  ASSERT_TRUE(down->trial(-1.0, why));
  EXPECT_GT(-down->resistance(), 5.0 * Q_u);
  EXPECT_EQ(input_error(replaced(valid_case(), "vertical: {law: ala_bilinear}",
                                 "vertical: {law: ala_hyperbolic, stiffness: 1 MPa}"))
                .key(),
            "soil_zones[0].vertical.stiffness");
}

TEST(PipelineCase, GroundMovementListOfEveryPatternType) {
  const cases::PipelineCase c = read(with_loads(
      "  ground_movement:\n"
      "    - {type: longitudinal_block, start: 10 m, length: 10 m, displacement: 0.1 m}\n"
      "    - {type: longitudinal_ramp, start: 30 m, length: 20 m, displacement: 0.2 m}\n"
      "    - {type: longitudinal_sinusoidal, start: 50 m, length: 20 m, displacement: 0.1 m,\n"
      "       shape: half_sine}\n"
      "    - {type: transverse_block, start: 10 m, width: 10 m, direction: lateral,\n"
      "       displacement: 0.3 m}\n"
      "    - {type: transverse_distributed, start: 40 m, width: 20 m, direction: vertical,\n"
      "       displacement: -0.2 m}\n"
      "    - {type: transverse_step, chainage: 80 m, direction: lateral, displacement: 0.1 m}\n"
      "    - {type: fault_crossing, chainage: 90 m, offset: 1 m, crossing_angle: 60 deg,\n"
      "       width: 10 m, vertical_offset: 0.2 m}\n"
      "    - type: table\n"
      "      direction: vertical\n"
      "      chainage: [0 m, 100 m]\n"
      "      load_factor: [0, 1]\n"
      "      displacement: [[0 m, 0 m], [0 m, 0.1 m]]\n"
      "  stages:\n"
      "    - {name: move, ground_factor: 1, steps: 2}\n"));
  const auto& patterns = c.setup.ground.patterns();
  ASSERT_EQ(patterns.size(), 8u);
  using Kind = pipeline::GroundPattern::Kind;
  EXPECT_EQ(patterns[2].kind, Kind::half_sine);
  EXPECT_EQ(patterns[4].kind, Kind::cosine);
  EXPECT_EQ(patterns[4].component, 2);
  EXPECT_NEAR(patterns[6].angle, M_PI / 3, 1e-12);
  EXPECT_DOUBLE_EQ(c.setup.ground.at(15.0)[0], 0.1);
  EXPECT_DOUBLE_EQ(c.setup.ground.at(15.0)[1], 0.3 - 0.05);     // block and the step's -delta/2
  EXPECT_NEAR(c.setup.ground.at(50.0)[2], -0.2 + 0.05, 1e-12);  // bell crest and the table
  EXPECT_NEAR(c.setup.ground.at(99.0)[0], std::cos(M_PI / 3), 1e-12);
}

TEST(PipelineCase, BadGroundMovementNamesTheKey) {
  auto bad = [](const std::string& pattern) {
    return input_error(
        with_loads("  ground_movement:\n" + pattern + "  stages:\n    - {ground_factor: 1}\n"));
  };
  EXPECT_EQ(
      bad("    - {type: longitudinal_ramp, start: 90 m, length: 20 m, displacement: 1 m}\n").key(),
      "loads.ground_movement[0].length");
  EXPECT_EQ(bad("    - {type: transverse_block, start: 10 m, width: 0 m, direction: lateral,"
                " displacement: 1 m}\n")
                .key(),
            "loads.ground_movement[0].width");
  EXPECT_EQ(bad("    - {type: transverse_block, start: 10 m, width: 5 m, direction: axial,"
                " displacement: 1 m}\n")
                .key(),
            "loads.ground_movement[0].direction");
  EXPECT_EQ(bad("    - {type: fault_crossing, chainage: 98 m, offset: 1 m, crossing_angle: 45 deg,"
                " width: 10 m}\n")
                .key(),
            "loads.ground_movement[0].width");
  EXPECT_EQ(bad("    - {type: fault_crossing, chainage: 50 m, offset: 1 m, crossing_angle: 45,"
                " width: 10 m}\n")
                .key(),
            "loads.ground_movement[0].crossing_angle");
  EXPECT_EQ(bad("    - {type: longitudinal_sinusoidal, start: 10 m, length: 20 m,"
                " displacement: 1 m, shape: square}\n")
                .key(),
            "loads.ground_movement[0].shape");
  EXPECT_EQ(bad("    - {type: table, direction: axial, chainage: [0 m, 50 m],"
                " load_factor: [0, 1], displacement: [[0 m, 0 m]]}\n")
                .key(),
            "loads.ground_movement[0].displacement");
  EXPECT_EQ(bad("    - {type: table, direction: axial, chainage: [0 m, 50 m],"
                " load_factor: [1, 0], displacement: [[0 m, 0 m], [0 m, 1 m]]}\n")
                .key(),
            "loads.ground_movement[0].load_factor[1]");
  // A table's values keep the scalar displacement's range, shown in the unit written.
  const core::InputError far =
      bad("    - {type: table, direction: axial, chainage: [0 m, 50 m],"
          " load_factor: [0, 1], displacement: [[0 m, 0 m], [0 m, 150000 mm]]}\n");
  EXPECT_EQ(far.key(), "loads.ground_movement[0].displacement[1][1]");
  EXPECT_NE(std::string(far.what()).find("must be in [-100000, 100000] mm; got 150000 mm"),
            std::string::npos)
      << far.what();
  EXPECT_EQ(bad("    - {type: longitudinal_block, start: 10 m, length: 20 m,"
                " displacement: -101 m}\n")
                .key(),
            "loads.ground_movement[0].displacement");
  const core::InputError e =
      bad("    - {type: longitudinal_block, strat: 10 m, length: 20 m, displacement: 1 m}\n");
  EXPECT_NE(std::string(e.what()).find("did you mean 'start'"), std::string::npos) << e.what();
  EXPECT_EQ(bad("    - {type: landslide, start: 10 m}\n").key(), "loads.ground_movement[0].type");
}

TEST(PipelineCase, HistoryCyclesAfterStages) {
  const cases::PipelineCase c = read(
      with_loads("  stages:\n"
                 "    - {name: pressurise, pressure: 10 MPa, steps: 2}\n"
                 "  history:\n"
                 "    cycles: {count: 3, temperature_high: 60 K, steps_heat: 4, steps_cool: 3,\n"
                 "             steps_hold: 1}\n"));
  const auto& s = c.setup.stages;
  ASSERT_EQ(s.size(), 1u + 3u * 3u);
  EXPECT_EQ(s[0].cycle, 0);
  EXPECT_EQ(s[1].name, "heat 1");
  EXPECT_DOUBLE_EQ(s[1].dT, 60.0);
  EXPECT_DOUBLE_EQ(s[1].pressure, 10e6);  // the pressure carries over
  EXPECT_EQ(s[1].steps, 4);
  EXPECT_EQ(s[2].name, "hold 1");
  EXPECT_EQ(s.back().cycle, 3);
  EXPECT_DOUBLE_EQ(s.back().dT, 0.0);
  const cases::PipelineCase p =
      read(with_loads("  history:\n"
                      "    cycles: {count: 2, temperature_low: 5 K, temperature_high: 60 K,\n"
                      "             pressure_low: 0 MPa, pressure_high: 8 MPa}\n"));
  ASSERT_EQ(p.setup.stages.size(), 5u);  // to the shut-down state first
  EXPECT_DOUBLE_EQ(p.setup.stages[1].pressure, 8e6);
  EXPECT_DOUBLE_EQ(p.setup.stages[2].pressure, 0.0);
}

TEST(PipelineCase, HistoryTableRowsAndCsvFile) {
  const cases::PipelineCase c =
      read(with_loads("  history:\n"
                      "    table:\n"
                      "      steps: 3\n"
                      "      rows:\n"
                      "        - [0 h, 0 K, 0 MPa]\n"
                      "        - [1 h, 0 K, 10 MPa]\n"
                      "        - [2 h, 60 K, 10 MPa]\n"
                      "        - [3 h, 0 K, 10 MPa]\n"
                      "        - [4 h, 50 K, 10 MPa]\n"));
  const auto& s = c.setup.stages;
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0].name, "1 h");
  EXPECT_EQ(s[0].cycle, 0);
  EXPECT_EQ(s[1].cycle, 1);
  EXPECT_EQ(s[3].cycle, 2);
  EXPECT_DOUBLE_EQ(s[3].dT, 50.0);
  const fs::path csv =
      fs::temp_directory_path() / ("aspi_history_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(csv) << "time, temperature_change, pressure\n0 h, 0 K, 0 MPa\n"
                        "1 h, 40 K, 5 MPa\n2 h, 0 K, 0 MPa\n";
  const cases::PipelineCase f =
      read(with_loads("  history:\n    table: {file: " + csv.string() + "}\n"));
  ASSERT_EQ(f.setup.stages.size(), 2u);
  EXPECT_DOUBLE_EQ(f.setup.stages[0].pressure, 5e6);
  EXPECT_EQ(f.setup.stages[0].steps, 10);
  std::ofstream(csv) << "time, temperature_change, pressure\n0 h, 0 K, 0 MPa\n1 h, 40, 5 MPa\n";
  const core::InputError e =
      input_error(with_loads("  history:\n    table: {file: " + csv.string() + "}\n"));
  EXPECT_EQ(e.location().line, 3);
  EXPECT_NE(std::string(e.what()).find("temperature_change"), std::string::npos) << e.what();
  fs::remove(csv);
}

TEST(PipelineCase, BadHistoryNamesTheKey) {
  auto bad = [](const std::string& history) {
    return input_error(with_loads("  history:\n" + history));
  };
  EXPECT_EQ(bad("    cycles: {count: 0, temperature_high: 60 K}\n").key(),
            "loads.history.cycles.count");
  EXPECT_EQ(bad("    cycles: {count: 2, temperature_high: 60}\n").key(),
            "loads.history.cycles.temperature_high");
  EXPECT_EQ(bad("    cycles: {count: 2, temperature_low: 70 K, temperature_high: 60 K}\n").key(),
            "loads.history.cycles.temperature_high");
  EXPECT_EQ(bad("    cycles: {count: 2, temperature_high: 60 K, pressure: 1 MPa,"
                " pressure_high: 2 MPa}\n")
                .key(),
            "loads.history.cycles.pressure");
  EXPECT_EQ(bad("    cycles: {count: 2, temperature_high: 60 K, steps_heat: 0}\n").key(),
            "loads.history.cycles.steps_heat");
  const core::InputError e = bad("    cycles: {count: 2, temperature_high: 60 K, step_heat: 3}\n");
  EXPECT_NE(std::string(e.what()).find("did you mean 'steps_heat'"), std::string::npos) << e.what();
  EXPECT_EQ(bad("    table: {rows: [[0 h, 10 K]]}\n").key(), "loads.history.table.rows[0]");
  EXPECT_EQ(bad("    table: {rows: [[0 h, 10 K, -1 MPa]]}\n").key(),
            "loads.history.table.rows[0][2]");
  EXPECT_EQ(bad("    table: {rows: [[0 h, 10, 1 MPa]]}\n").key(), "loads.history.table.rows[0][1]");
  // A row's values keep the ranges of a stage's keys, shown in the unit written.
  const core::InputError hot = bad("    table: {rows: [[0 h, 0 K, 1 MPa], [1 h, 600 K, 1 MPa]]}\n");
  EXPECT_EQ(hot.key(), "loads.history.table.rows[1][1]");
  EXPECT_NE(std::string(hot.what()).find("must be in [-500, 500] K; got 600 K"), std::string::npos)
      << hot.what();
  EXPECT_NE(std::string(bad("    table: {rows: [[0 h, 0 K, 2000000 kPa]]}\n").what())
                .find("must be in [0, 1e+06] kPa; got 2000000 kPa"),
            std::string::npos);
  EXPECT_EQ(bad("    cycles: {count: 2, temperature_high: 60 K}\n"
                "    table: {rows: [[0 h, 10 K, 1 MPa]]}\n")
                .key(),
            "loads.history");
}

TEST(PipelineCase, MoreLoadIncrementsThanTheLimitAreRefusedAtTheKey) {
  // A million cycles of 10 + 10 increments: 2e7, refused before the cycles are built.
  const core::InputError e =
      input_error(with_loads("  history:\n    cycles: {count: 1000000, temperature_high: 60 K}\n"));
  EXPECT_EQ(e.key(), "loads.history.cycles.count") << e.what();
  EXPECT_GT(e.location().line, 0) << e.what();
  EXPECT_NE(std::string(e.what()).find("2e+07 load increments; at most 1e+06"), std::string::npos)
      << e.what();
  // Many stages that add up beyond the limit: refused at loads.stages.
  std::string stages = "  stages:\n";
  for (int k = 0; k < 11; ++k) stages += "    - {temperature_change: 30 K, steps: 100000}\n";
  EXPECT_EQ(input_error(with_loads(stages)).key(), "loads.stages");
}

TEST(PipelineCase, APipelineThatNeedsMoreMemoryThanTheMachineHasIsRefusedUpFront) {
  const io::InputNode root = io::InputNode::from_string(valid_case(), "pipe_case.yaml");
  const cases::PipelineCase c = cases::read_pipeline_case(root);  // 10 elements: about 40 to 80 kB
  EXPECT_NO_THROW(cases::check_pipeline_memory(root, c, 1e9));
  try {
    cases::check_pipeline_memory(root, c, 1e4);
    ADD_FAILURE() << "accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.key(), "element_size");
    EXPECT_EQ(e.location().line, 11) << e.what();
    EXPECT_NE(std::string(e.what()).find("this machine has 1e-05 GB"), std::string::npos)
        << e.what();
  }
}

TEST(PipelineCase, NotesAndTitlesAreText) {
  EXPECT_EQ(input_error(replaced(valid_case(), "title: short heated pipe", "title: [a, b]")).key(),
            "title");
  EXPECT_EQ(input_error(valid_case() + "notes: {x: 1}\n").key(), "notes");
}

TEST(PipelineCase, RepositoryCasesReadWithTheirLoads) {
  const fs::path dir = fs::path(ASPI_SOURCE_DIR) / "cases" / "pipeline";
  const cases::PipelineCase cycles =
      cases::read_pipeline_case_file(dir / "hot_pipeline_2km_cycles.yaml");
  ASSERT_EQ(cycles.setup.stages.size(), 201u);  // pressurise, then 100 x (heat, cool)
  EXPECT_EQ(cycles.setup.stages.back().cycle, 100);
  EXPECT_EQ(cycles.zones[0].axial_law, "tz_simple1");
  const cases::PipelineCase fault = cases::read_pipeline_case_file(dir / "fault_crossing_1km.yaml");
  ASSERT_EQ(fault.setup.ground.patterns().size(), 1u);
  const auto far = fault.setup.ground.at(900.0);
  EXPECT_NEAR(far[0], 0.5, 1e-12);  // Delta cos(60 deg)
  EXPECT_NEAR(far[1], std::sqrt(3.0) / 2, 1e-12);
  EXPECT_NEAR(far[2], 0.1, 1e-12);
}

TEST(PipelineCase, EndsFixedFreeOrPrescribedPerDof) {
  const cases::PipelineCase plain = read(valid_case());
  EXPECT_EQ(plain.setup.fixed_start,
            (std::array<bool, 6>{false, false, false, true, false, false}));
  EXPECT_FALSE(plain.setup.moves_ends());
  const std::string moving =
      replaced(replaced(valid_case(), "soil_zones:\n",
                        "ends:\n  start: {ux: 50 mm, uy: fixed, rx: free, rz: 0.5 deg}\n"
                        "  end: anchored\nsoil_zones:\n"),
               "      steps: 2\n", "      ground_factor: 1\n      steps: 2\n");
  const cases::PipelineCase c = read(moving);
  EXPECT_EQ(c.setup.fixed_start, (std::array<bool, 6>{true, true, false, false, false, true}));
  EXPECT_EQ(c.setup.fixed_end, (std::array<bool, 6>{true, true, true, true, true, true}));
  EXPECT_DOUBLE_EQ(c.setup.prescribed_start[0], 0.05);
  EXPECT_DOUBLE_EQ(c.setup.prescribed_start[1], 0.0);
  EXPECT_NEAR(c.setup.prescribed_start[5], 0.5 * M_PI / 180.0, 1e-15);
  EXPECT_TRUE(c.setup.moves_ends());
  // A movement needs a unit, a known dof and a stage that applies it.
  EXPECT_EQ(input_error(replaced(moving, "ux: 50 mm", "ux: 0.05")).key(), "ends.start.ux");
  EXPECT_EQ(input_error(replaced(moving, "rz: 0.5 deg", "rz: 5 mm")).key(), "ends.start.rz");
  EXPECT_EQ(input_error(replaced(moving, "uy: fixed", "uw: fixed")).key(), "ends.start.uw");
  EXPECT_EQ(input_error(replaced(moving, "end: anchored", "end: held")).key(), "ends.end");
  EXPECT_EQ(input_error(replaced(moving, "      ground_factor: 1\n", "")).key(), "loads.stages");
}

/// `aspi run` in-process inside a fresh folder.
class PipelineRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("aspi_pipeline_case_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    core::Logger::set_stream(&log_);
  }
  void TearDown() override {
    core::Logger::set_stream(nullptr);
    core::Logger::set_level(core::LogLevel::normal);
    fs::remove_all(dir_);
  }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  /// `aspi ARGS...` through the CLI entry point; its exit code.
  static int aspi(std::vector<std::string> args) {
    args.insert(args.begin(), "aspi");
    std::vector<char*> argv;
    for (auto& s : args) argv.push_back(s.data());
    return run_cli(static_cast<int>(argv.size()), argv.data());
  }
  /// `aspi run FILE --out OUT -q EXTRA...`.
  static int aspi_run(const fs::path& file, const fs::path& out,
                      const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {"run", file.string(), "--out", out.string(), "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    return aspi(args);
  }
  fs::path dir_;
  std::ostringstream log_;
};

TEST_F(PipelineRun, BadInputExitsTwoAndWritesNothing) {
  const fs::path out = dir_ / "out";
  EXPECT_EQ(aspi_run(write("bad.yaml", valid_case("-100 m")), out), core::kExitInput);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_NE(log_.str().find("bad.yaml:10:"), std::string::npos) << log_.str();
}

TEST_F(PipelineRun, EmptyOrUnwritableOutIsBadInputAndWritesNothing) {
  const fs::path file = write("short.yaml", valid_case());
  EXPECT_EQ(aspi({"run", file.string(), "--out", "", "-q"}), core::kExitInput);
  fs::create_directories(dir_ / "locked");
  fs::permissions(dir_ / "locked", fs::perms::owner_read | fs::perms::owner_exec);
  if (::access((dir_ / "locked").c_str(), W_OK) != 0) {  // (root may write anyway)
    log_.str("");
    EXPECT_EQ(aspi_run(file, dir_ / "locked" / "out"), core::kExitInput);
    EXPECT_NE(log_.str().find("not writable"), std::string::npos) << log_.str();
    EXPECT_FALSE(fs::exists(dir_ / "locked" / "out"));
  }
  fs::permissions(dir_ / "locked", fs::perms::owner_all);
}

TEST_F(PipelineRun, PetscOptionsPetscRefusesOrNothingReadsAreBadInputAtTheirKey) {
  // Line 32 of the case is the petsc_options line; the location is the option's value.
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"{snes_type: bogus}",
       "pipe_options.yaml:32:28: key 'petsc_options.snes_type': PETSc refused it"},
      {"{snes_rtol: 1e-8, snes_rtoll: 1e-8}",
       "pipe_options.yaml:32:46: key 'petsc_options.snes_rtoll': no PETSc solver reads"}};
  for (const auto& [options, expected] : bad) {
    log_.str("");
    const fs::path out = dir_ / "out";
    EXPECT_EQ(
        aspi_run(write("pipe_options.yaml", valid_case() + "petsc_options: " + options + "\n"),
                 out),
        core::kExitInput)
        << options;
    EXPECT_NE(log_.str().find(expected), std::string::npos) << log_.str();
    EXPECT_FALSE(fs::exists(out)) << options;
  }
  EXPECT_EQ(
      aspi_run(write("ok.yaml", valid_case() + "petsc_options: {snes_rtol: 1e-8}\n"), dir_ / "ok"),
      core::kExitOk)
      << log_.str();
}

TEST_F(PipelineRun, ARerunOfAnotherCaseRemovesTheFormerRunsFiles) {
  // A pipeline run, then an element test into the same folder: the pipeline's profiles, VTU
  // files and checkpoint go; a file of the user's stays.
  const fs::path out = dir_ / "out";
  ASSERT_EQ(aspi_run(write("short.yaml", valid_case()), out), core::kExitOk) << log_.str();
  ASSERT_TRUE(fs::exists(out / "profiles.csv"));
  ASSERT_TRUE(fs::exists(out / "checkpoint.bin"));
  std::ofstream(out / "mine.txt") << "kept\n";
  const std::string element =
      "kind: pullout\ntitle: short\ninterface: " ASPI_SOURCE_DIR
      "/models/interfaces/fujian_sand_rough.yaml\n"
      "pipe: {diameter: 102 mm, wall_thickness: 4 mm, density: 7930 kg/m^3}\n"
      "box: {nominal_pressure: 34 kPa}\nprotocol: {type: monotonic, displacement: 0.2 mm}\n"
      "step: 0.02 mm\n";
  ASSERT_EQ(aspi_run(write("element.yaml", element), out), core::kExitOk) << log_.str();
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "history.csv"));
  EXPECT_FALSE(fs::exists(out / "profiles.csv"));
  EXPECT_FALSE(fs::exists(out / "envelopes.csv"));
  EXPECT_FALSE(fs::exists(out / "checkpoint.bin"));
  EXPECT_TRUE(fs::exists(out / "mine.txt"));
}

TEST_F(PipelineRun, ShortRunWritesSummaryHistoryAndProfiles) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(aspi_run(write("short.yaml", valid_case()), out), core::kExitOk) << log_.str();
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  for (const char* key :
       {"max_tensile_axial_strain", "max_tensile_axial_strain_chainage_m",
        "max_compressive_axial_strain", "max_compressive_axial_strain_chainage_m",
        "max_axial_force_kN", "min_axial_force_kN", "max_abs_axial_force_kN",
        "start_axial_displacement_mm", "end_axial_displacement_mm", "steps", "newton_iterations"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_EQ(s["kind"], "pipeline");
  EXPECT_EQ(s["steps"].get<int>(), 2);
  EXPECT_GE(s["newton_iterations"].get<int>(), 2);
  // case.yaml is the case's text as it was read.
  std::ifstream case_copy(out / "case.yaml", std::ios::binary);
  std::ostringstream copied;
  copied << case_copy.rdbuf();
  EXPECT_EQ(copied.str(), valid_case());
  // Heating pushes the ends outwards and puts the middle in compression, below the fully
  // restrained force EA alpha dT.
  EXPECT_LT(s["start_axial_displacement_mm"].get<double>(), 0.0);
  EXPECT_GT(s["end_axial_displacement_mm"].get<double>(), 0.0);
  const double A = M_PI * (0.3239 * 0.3239 - (0.3239 - 0.019) * (0.3239 - 0.019)) / 4.0;
  const double EA = 207e9 * A;
  const double N_min = s["min_axial_force_kN"].get<double>() * 1e3;
  EXPECT_LT(N_min, 0.0);
  EXPECT_GT(N_min, -EA * 11.7e-6 * 30.0);
  // No bending under temperature alone: the mechanical strain is N / EA where N is extreme.
  EXPECT_NEAR(s["max_compressive_axial_strain"].get<double>(), N_min / EA,
              1e-6 * std::abs(N_min / EA));
  EXPECT_DOUBLE_EQ(s["max_compressive_axial_strain_chainage_m"].get<double>(),
                   s["min_axial_force_kN_chainage_m"].get<double>());

  std::ifstream profiles(out / "profiles.csv");
  std::string header, line;
  std::getline(profiles, header);
  for (const char* column : {"chainage_m", "ux_mm", "uy_mm", "uz_mm", "axial_force_kN",
                             "axial_strain", "curvature_y_1_per_m", "soil_axial_kN_per_m",
                             "soil_lateral_kN_per_m", "soil_vertical_kN_per_m"})
    EXPECT_NE(header.find(column), std::string::npos) << column;
  int rows = 0;
  while (std::getline(profiles, line)) ++rows;
  EXPECT_EQ(rows, 11);  // one per node
  std::ifstream history(out / "history.csv");
  rows = -1;
  while (std::getline(history, line)) ++rows;
  EXPECT_EQ(rows, 2);
}

// profiles.csv streams as the run goes: a run paused by --max-steps and resumed writes the
// same rows as an uninterrupted one, none repeated or missing.
TEST_F(PipelineRun, PausedAndResumedRunWritesTheSameProfiles) {
  const std::string yaml = replaced(valid_case(), "      steps: 2\n", "      steps: 6\n") +
                           "output: {profiles: every_n_steps, profiles_every: 1}\n";
  const fs::path file = write("stream.yaml", yaml);
  auto run = [&](const fs::path& out, std::vector<std::string> extra) {
    return aspi_run(file, out, extra);
  };
  const fs::path whole = dir_ / "whole", parts = dir_ / "parts";
  ASSERT_EQ(run(whole, {}), core::kExitOk) << log_.str();
  ASSERT_EQ(run(parts, {"--max-steps", "2"}), 75) << log_.str();
  EXPECT_FALSE(fs::exists(parts / "profiles.csv"));
  EXPECT_TRUE(fs::exists(parts / "profiles.csv.part"));
  ASSERT_EQ(run(parts, {"--resume", "--max-steps", "2"}), 75) << log_.str();
  ASSERT_EQ(run(parts, {"--resume"}), core::kExitOk) << log_.str();
  auto text = [](const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    std::ostringstream t;
    t << in.rdbuf();
    return t.str();
  };
  const std::string reference = text(whole / "profiles.csv");
  EXPECT_EQ(std::count(reference.begin(), reference.end(), '\n'), 1 + 6 * 11);
  EXPECT_EQ(text(parts / "profiles.csv"), reference);
  EXPECT_FALSE(fs::exists(parts / "profiles.csv.part"));
}

// An end moved far sideways turns the last elements' chords beyond the moderate-rotation
// element's 0.3 rad: the run finishes, logs a warning and lists it in summary.json.
TEST_F(PipelineRun, ChordRotationBeyondTheElementValidityIsWarned) {
  const std::string yaml =
      replaced(replaced(valid_case(), "soil_zones:\n", "ends: {end: {uy: 8 m}}\nsoil_zones:\n"),
               "      steps: 2\n", "      ground_factor: 1\n      steps: 2\n");
  const fs::path out = dir_ / "out", file = write("turn.yaml", yaml);
  // Not quiet: a warning is not an error, and -q prints errors only.
  ASSERT_EQ(aspi({"run", file.string(), "--out", out.string()}), core::kExitOk) << log_.str();
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_GT(s["max_element_chord_rotation_rad"].get<double>(), 0.3);
  EXPECT_GT(s["max_element_chord_rotation_rad_chainage_m"].get<double>(), 50.0);
  ASSERT_EQ(s["warnings"].size(), 1u);
  EXPECT_NE(s["warnings"][0].get<std::string>().find("chord rotation"), std::string::npos);
  EXPECT_NE(log_.str().find("chord rotation"), std::string::npos) << log_.str();
  // The end followed its prescribed movement; the support holds it against the soil.
  EXPECT_NEAR(s["end_lateral_displacement_mm"].get<double>(), 8000.0, 1e-6);
  EXPECT_GT(s["end_reactions"]["end_force_y_kN"].get<double>(), 0.0);
}

// An interface model included from a file (and its soil, included from the model) is part of
// the inputs: editing it between a pause and a resume is refused, as an edit of the case is.
TEST_F(PipelineRun, ResumeRefusesAnEditedIncludedModel) {
  const fs::path models = fs::path(ASPI_SOURCE_DIR) / "models";
  fs::create_directories(dir_ / "interfaces");
  fs::create_directories(dir_ / "soils");
  fs::copy_file(models / "interfaces" / "fujian_sand_rough.yaml",
                dir_ / "interfaces" / "fujian_sand_rough.yaml");
  fs::copy_file(models / "soils" / "fujian_sand_dense.yaml",
                dir_ / "soils" / "fujian_sand_dense.yaml");
  const std::string yaml =
      replaced(replaced(valid_case(), "      steps: 2\n", "      steps: 4\n"),
               "    axial: {law: linear, stiffness: 5 MPa}\n",
               "    axial: {law: interface, model: interfaces/fujian_sand_rough.yaml}\n");
  const fs::path file = write("included.yaml", yaml), out = dir_ / "out";
  const cases::PipelineCase c = cases::read_pipeline_case_file(file);
  EXPECT_NE(c.included_text.find("fujian_sand_rough.yaml\n"), std::string::npos);
  EXPECT_NE(c.included_text.find("fujian_sand_dense.yaml\n"), std::string::npos);  // nested
  ASSERT_EQ(aspi_run(file, out, {"--max-steps", "1"}), 75) << log_.str();
  // An edit of the soil file two includes away (the digest takes the text: a comment counts).
  const fs::path soil = dir_ / "soils" / "fujian_sand_dense.yaml";
  std::ifstream in(soil);
  std::ostringstream text;
  text << in.rdbuf();
  in.close();
  std::ofstream(soil) << text.str() << "# edited after the pause\n";
  log_.str("");
  EXPECT_EQ(aspi_run(file, out, {"--resume"}), core::kExitInput);
  EXPECT_NE(log_.str().find("other inputs"), std::string::npos) << log_.str();
}

// The same end movement with the corotational element on 1 m elements: the chords still turn
// beyond 0.3 rad, but the elements' own deformation (their local rotation) stays small, so
// nothing is warned.
TEST_F(PipelineRun, CorotationalElementTakesTheLargeRotationWithoutWarning) {
  const std::string yaml = replaced(
      replaced(replaced(valid_case(), "soil_zones:\n", "ends: {end: {uy: 8 m}}\nsoil_zones:\n"),
               "      steps: 2\n", "      ground_factor: 1\n      steps: 2\n"),
      "element_size: 10 m\n", "element_size: 1 m\ngeometry: corotational\n");
  const fs::path out = dir_ / "out", file = write("turn.yaml", yaml);
  ASSERT_EQ(aspi_run(file, out), core::kExitOk) << log_.str();
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_GT(s["max_element_chord_rotation_rad"].get<double>(), 0.3);
  EXPECT_LT(s["max_element_local_rotation_rad"].get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(s["element_local_rotation_limit_rad"].get<double>(), 0.3);
  EXPECT_FALSE(s.contains("element_chord_rotation_limit_rad"));
  EXPECT_TRUE(s["warnings"].empty()) << s["warnings"];
  EXPECT_NEAR(s["end_lateral_displacement_mm"].get<double>(), 8000.0, 1e-6);
}

// --- pipe steel, alignment and geometry (pipeline_case_pipe.cpp) ----------------------------

TEST(PipelineCase, SteelGradeAlignmentAndGeometry) {
  std::string yaml = replaced(valid_case(), "  density: 7850 kg/m^3\n",
                              "  density: 7850 kg/m^3\n"
                              "  steel:\n"
                              "    law: ramberg_osgood\n"
                              "    yield_strength: 448 MPa\n"
                              "    ultimate_strength: 531 MPa\n"
                              "    exponent: 15\n"
                              "    fibres: 24\n");
  yaml = replaced(yaml, "length: 100 m\n",
                  "geometry: nonlinear\n"
                  "alignment:\n"
                  "  - [0 m, 0 m, -1.2 m]\n"
                  "  - {x: 60 m, y: 0 m, z: -1.2 m, bend_radius: 20 m}\n"
                  "  - [60 m, 60 m, -1.2 m]\n");
  const cases::PipelineCase c = read(yaml);
  EXPECT_EQ(c.setup.steel.kind, pipeline::SteelLaw::Kind::ramberg_osgood);
  EXPECT_DOUBLE_EQ(c.setup.steel.sigma_y, 448e6);
  EXPECT_DOUBLE_EQ(c.setup.steel.sigma_u, 531e6);
  EXPECT_DOUBLE_EQ(c.setup.steel.n, 15.0);
  EXPECT_EQ(c.setup.fibres, 24);
  EXPECT_EQ(c.setup.geometry, pipeline::PipelineSetup::Geometry::nonlinear);
  // The length comes from the alignment: two legs less the tangent lengths plus the arc.
  EXPECT_NEAR(c.setup.length, 120.0 - 40.0 + 20.0 * M_PI / 2, 1e-9);
  EXPECT_NEAR(c.setup.alignment.position(c.setup.length)[1], 60.0, 1e-9);

  const std::string bilinear = replaced(replaced(yaml, "law: ramberg_osgood", "law: bilinear"),
                                        "    exponent: 15\n", "    uniform_strain: 0.06\n");
  const cases::PipelineCase b = read(bilinear);
  EXPECT_EQ(b.setup.steel.kind, pipeline::SteelLaw::Kind::bilinear);
  EXPECT_DOUBLE_EQ(b.setup.steel.eps_u, 0.06);
  // Without steel: or geometry:, the elastic linear pipe of before.
  const cases::PipelineCase d = read(valid_case());
  EXPECT_TRUE(d.setup.steel.elastic());
  EXPECT_EQ(d.setup.geometry, pipeline::PipelineSetup::Geometry::linear);
  EXPECT_TRUE(d.setup.alignment.empty());
}

TEST(PipelineCase, BadSteelAndAlignmentNameTheKey) {
  const std::string steel = replaced(valid_case(), "  density: 7850 kg/m^3\n",
                                     "  density: 7850 kg/m^3\n"
                                     "  steel:\n"
                                     "    law: bilinear\n"
                                     "    yield_strength: 448\n"
                                     "    ultimate_strength: 531 MPa\n");
  const core::InputError e = input_error(steel);
  EXPECT_EQ(e.key(), "pipe.steel.yield_strength");
  EXPECT_EQ(e.location().line, 12);
  EXPECT_EQ(input_error(replaced(steel, "448\n", "448 MPa\n    exponent: 15\n")).key(),
            "pipe.steel.exponent");  // not a key of the bilinear law
  EXPECT_EQ(
      input_error(replaced(replaced(steel, "448\n", "448 MPa\n"), "531 MPa", "400 MPa")).key(),
      "pipe.steel.ultimate_strength");
  EXPECT_EQ(input_error(replaced(valid_case(), "length: 100 m\n", "geometry: curved\n")).key(),
            "geometry");
  const std::string align = replaced(valid_case(), "length: 100 m\n",
                                     "alignment:\n"
                                     "  - [0 m, 0 m, -1.2 m]\n"
                                     "  - [100 m, 0, -1.2 m]\n");
  const core::InputError a = input_error(align);
  EXPECT_EQ(a.key(), "alignment[1][1]");
  EXPECT_EQ(a.location().line, 12);
  // A length that disagrees with the alignment, and bends that do not fit on their legs.
  EXPECT_EQ(input_error(replaced(align, "[100 m, 0, -1.2 m]", "[90 m, 0 m, -1.2 m]\nlength: 100 m"))
                .key(),
            "length");
  EXPECT_EQ(input_error(replaced(align, "  - [100 m, 0, -1.2 m]\n",
                                 "  - {x: 50 m, y: 0 m, z: -1.2 m, bend_radius: 500 m}\n"
                                 "  - [50 m, 50 m, -1.2 m]\n"))
                .key(),
            "alignment");
}

}  // namespace
}  // namespace aspi::app
