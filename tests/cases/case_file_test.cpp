// Unit tests of cases/case_file.hpp: valid cases in SI, and every kind of bad input located.
#include "cases/case_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cases/case_setup.hpp"
#include "core/errors.hpp"

namespace aspi::cases {
namespace {

namespace fs = std::filesystem;
using core::InputError;

const std::string kSource = ASPI_SOURCE_DIR;
const std::string kRough = kSource + "/models/interfaces/fujian_sand_rough.yaml";
const std::string kSand = kSource + "/models/soils/fujian_sand_dense.yaml";
const std::string kFile = "cases/test_case.yaml";  // pseudo file name shown in errors

// A valid pull-out case; the comments give the 1-based line numbers the tests refer to.
std::vector<std::string> base_lines() {
  return {
      "kind: pullout",                     // 1
      "title: Rough-34 short",             // 2
      "interface: " + kRough,              // 3
      "pipe:",                             // 4
      "  diameter: 102 mm",                // 5
      "  wall_thickness: 4 mm",            // 6
      "  density: 7930 kg/m^3",            // 7
      "box:",                              // 8
      "  nominal_pressure: 34 kPa",        // 9
      "suction: 0 kPa",                    // 10
      "protocol:",                         // 11
      "  type: monotonic",                 // 12
      "  displacement: 2 mm",              // 13
      "step: 0.02 mm",                     // 14
      "measured:",                         // 15
      "  peak_resistance: 9.49 kN/m",      // 16
      "  critical_displacement: 2.85 mm",  // 17
  };
}

std::string join(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  return text;
}

/// The base case with line `line` (1-based) replaced by `text` (several lines allowed).
std::string with_line(int line, const std::string& text) {
  auto lines = base_lines();
  lines.at(static_cast<std::size_t>(line - 1)) = text;
  return join(lines);
}

cases::CaseDefinition read_text(const std::string& yaml) {
  return cases::read_case(io::InputNode::from_string(yaml, kFile));
}

/// Reads `yaml`, expects an InputError and checks that it names the file, line, column and key
/// (what() has the "file:line:column: key 'key': " form) and contains `part`.
void expect_error(const std::string& yaml, const std::string& key, int line, int column,
                  const std::string& part) {
  try {
    read_text(yaml);
    ADD_FAILURE() << "no InputError for key " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.location().file, kFile);
    EXPECT_EQ(e.location().line, line) << e.what();
    if (column > 0) EXPECT_EQ(e.location().column, column) << e.what();
    EXPECT_GT(e.location().column, 0) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    const std::string what = e.what();
    std::ostringstream prefix;
    prefix << kFile << ":" << line << ":" << e.location().column << ": key '" << key << "': ";
    EXPECT_EQ(what.rfind(prefix.str(), 0), 0u) << what;
    EXPECT_NE(what.find(part), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
  }
}

TEST(CaseFile, ReadsAPulloutCaseInSi) {
  const cases::CaseDefinition c = read_text(join(base_lines()));
  EXPECT_EQ(c.kind, cases::CaseKind::pullout);
  EXPECT_EQ(c.name, "test_case");
  EXPECT_EQ(c.title, "Rough-34 short");
  EXPECT_DOUBLE_EQ(c.pipe.D, 0.102);
  EXPECT_DOUBLE_EQ(c.pipe.wall, 0.004);
  EXPECT_DOUBLE_EQ(c.pipe.density, 7930.0);
  EXPECT_DOUBLE_EQ(c.nominal_pressure, 34e3);
  EXPECT_DOUBLE_EQ(c.suction, 0.0);
  EXPECT_DOUBLE_EQ(c.step, 2e-5);
  EXPECT_EQ(c.protocol.cycles, 0);
  EXPECT_DOUBLE_EQ(c.protocol.monotonic_displacement, 2e-3);
  ASSERT_TRUE(c.measured.peak_resistance.has_value());
  EXPECT_DOUBLE_EQ(*c.measured.peak_resistance, 9490.0);
  EXPECT_DOUBLE_EQ(*c.measured.critical_displacement, 2.85e-3);
  EXPECT_FALSE(c.measured.degradation_factor.has_value());
  EXPECT_EQ(c.interface.name, "Fujian sand on turned steel (rough)");
  EXPECT_TRUE(c.ala_coating.empty());
  const drivers::PulloutSetup setup = cases::make_pullout_setup(c);
  EXPECT_DOUBLE_EQ(setup.du, 2e-5);
  EXPECT_DOUBLE_EQ(setup.section.sigma_c, 34e3);
  EXPECT_GT(setup.section.k_cns, 0.0);
  EXPECT_THROW(cases::make_direct_shear_setup(c), std::invalid_argument);
}

TEST(CaseFile, DefaultsStepAndSuction) {
  auto lines = base_lines();
  lines[9] = "# no suction";
  lines[13] = "# default step";
  const cases::CaseDefinition c = read_text(join(lines));
  EXPECT_DOUBLE_EQ(c.step, cases::kDefaultStep);
  EXPECT_DOUBLE_EQ(c.suction, 0.0);
}

TEST(CaseFile, ReadsADirectShearCase) {
  const std::string yaml =
      "kind: direct_shear\n"
      "title: CNS shear of the rough interface\n"
      "interface: " +
      kRough +
      "\n"
      "normal: {type: cns, stress: 34 kPa, stiffness: 30 kPa/mm}\n"
      "protocol: {type: cyclic, amplitude: 1 mm, cycles: 3}\n"
      "step: 0.01 mm\n";
  const cases::CaseDefinition c = read_text(yaml);
  EXPECT_EQ(c.kind, cases::CaseKind::direct_shear);
  EXPECT_DOUBLE_EQ(c.normal_stress, 34e3);
  EXPECT_EQ(c.normal.kind, interface::NormalCondition::Kind::constant_stiffness);
  EXPECT_DOUBLE_EQ(c.normal.stiffness, 30e6);
  const drivers::DirectShearSetup setup = cases::make_direct_shear_setup(c);
  EXPECT_DOUBLE_EQ(setup.sigma_n0, 34e3);
  EXPECT_EQ(setup.protocol.cycles, 3);
}

// --- issue section 6: each kind of bad input, located ------------------------------------------

TEST(CaseFileBadInput, MalformedYaml) {
  // An unclosed flow mapping: the parser's error carries the file, line and column.
  try {
    read_text(with_line(9, "  nominal_pressure: {34 kPa"));
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.location().file, kFile);
    EXPECT_GT(e.location().line, 0);
    EXPECT_GT(e.location().column, 0);
    EXPECT_EQ(std::string(e.what()).rfind(kFile + ":", 0), 0u) << e.what();
  }
}

TEST(CaseFileBadInput, UnknownKeyWithDidYouMean) {
  expect_error(with_line(6, "  wall_thicknes: 4 mm"), "pipe.wall_thicknes", 6, 3,
               "did you mean 'wall_thickness'?");
  expect_error(with_line(10, "suctoin: 0 kPa"), "suctoin", 10, 1, "did you mean 'suction'?");
}

TEST(CaseFileBadInput, MissingKey) {
  expect_error(with_line(2, "# no title"), "title", 1, 1, "missing required key 'title'");
  expect_error(with_line(7, "  # no density"), "pipe.density", 5, 3,
               "missing required key 'density'");
}

TEST(CaseFileBadInput, BareNumberForDimensionalKey) {
  expect_error(with_line(5, "  diameter: 102"), "pipe.diameter", 5, 13, "bare number");
  expect_error(with_line(9, "  nominal_pressure: 34"), "box.nominal_pressure", 9, 21, "pressure");
}

TEST(CaseFileBadInput, WrongUnit) {
  expect_error(with_line(9, "  nominal_pressure: 34 mm"), "box.nominal_pressure", 9, 21,
               "pressure");
  expect_error(with_line(14, "step: 0.02 kPa"), "step", 14, 7, "length");
}

TEST(CaseFileBadInput, NegativeDiameter) {
  expect_error(with_line(5, "  diameter: -102 mm"), "pipe.diameter", 5, 13, "-102 mm");
}

TEST(CaseFileBadInput, OtherOutOfRangeCaseValues) {
  expect_error(with_line(6, "  wall_thickness: 60 mm"), "pipe.wall_thickness", 6, 19, "60 mm");
  expect_error(with_line(7, "  density: 0 kg/m^3"), "pipe.density", 7, 12, "0 kg/m^3");
  expect_error(with_line(9, "  nominal_pressure: -5 kPa"), "box.nominal_pressure", 9, 21, "-5");
  expect_error(with_line(10, "suction: -10 kPa"), "suction", 10, 10, "-10 kPa");
  expect_error(with_line(13, "  displacement: 0 mm"), "protocol.displacement", 13, 17, "0 mm");
  expect_error(with_line(14, "step: 0.5 mm"), "step", 14, 7, "0.5 mm");
  expect_error(with_line(14, "step: 0 mm"), "step", 14, 7, "0 mm");
  expect_error(with_line(12, "  type: cylic"), "protocol.type", 12, 9, "did you mean 'cyclic'");
  expect_error(with_line(1, "kind: pull_out"), "kind", 1, 7, "pullout");
}

TEST(CaseFileBadInput, SuctionInASoilWithoutRetentionCurve) {
  expect_error(with_line(10, "suction: 20 kPa"), "suction", 10, 10, "retention");
}

TEST(CaseFileBadInput, FrictionAngleOf90DegreesOrMore) {
  auto lines = base_lines();
  lines[2] =
      "interface:\n"            // 3
      "  kind: interface\n"     // 4
      "  name: inline rough\n"  // 5
      "  soil: " +
      kSand +
      "\n"                                                            // 6
      "  surface: {name: rough, R_max: 0.38 mm, hardness_HRA: 59}\n"  // 7
      "  friction: {delta_peak: 95 deg, delta_cs: 33.5 deg}\n"        // 8
      "  cns_model: {}";                                              // 9
  try {
    read_text(join(lines));
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.location().file, kFile);
    EXPECT_EQ(e.location().line, 8) << e.what();
    EXPECT_EQ(e.location().column, 26) << e.what();
    EXPECT_EQ(e.key(), "interface.friction.delta_peak");
    EXPECT_NE(std::string(e.what()).find("95 deg"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("90"), std::string::npos) << e.what();
  }
}

TEST(CaseFileBadInput, DegreeOfSaturationAboveOne) {
  expect_error(with_line(17, "  degree_of_saturation: 1.2"), "measured.degree_of_saturation", 17,
               25, "1.2");
  expect_error(with_line(17, "  degree_of_saturation: -0.1"), "measured.degree_of_saturation", 17,
               25, "-0.1");
}

/// The base case with a cyclic protocol: line 12 type, 13 amplitude, 14 cycles, 15 post-cyclic.
std::string cyclic(const std::string& amplitude, const std::string& cycles,
                   const std::string& post = "") {
  auto lines = base_lines();
  lines[11] = "  type: cyclic";
  lines[12] = "  amplitude: " + amplitude + "\n  cycles: " + cycles;
  if (!post.empty()) lines[12] += "\n  post_cyclic_displacement: " + post;
  return join(lines);
}

TEST(CaseFile, ReadsACyclicProtocol) {
  const cases::CaseDefinition c = read_text(cyclic("2.5 mm", "20", "20 mm"));
  EXPECT_EQ(c.protocol.cycles, 20);
  EXPECT_DOUBLE_EQ(c.protocol.amplitude, 2.5e-3);
  EXPECT_DOUBLE_EQ(c.protocol.post_cyclic_displacement, 20e-3);
  EXPECT_EQ(c.protocol.turning_points().size(), 61u);
}

TEST(CaseFileBadInput, MoreCyclesThanFitTheProtocol) {
  // 30 cycles of 20 mm travel 2.4 m, more than the 2 m a protocol may travel. Line 14 is the
  // cycles line (12 type, 13 amplitude).
  expect_error(cyclic("20 mm", "30"), "protocol.cycles", 14, 11, "do not fit");
  // 20 cycles of 20 mm (1.6 m) plus a 500 mm post-cyclic pull: 2.1 m.
  expect_error(cyclic("20 mm", "20", "500 mm"), "protocol.cycles", 14, 11, "2.1 m");
  // No amplitude: no cycle fits at all.
  expect_error(cyclic("0 mm", "10"), "protocol.cycles", 14, 11, "amplitude");
  // The same cycles with a travel that fits are fine.
  EXPECT_NO_THROW(read_text(cyclic("20 mm", "10")));
}

TEST(CaseFileBadInput, CyclesMustBeANonNegativeInteger) {
  expect_error(cyclic("2 mm", "-3"), "protocol.cycles", 14, 11, "-3");
  expect_error(cyclic("2 mm", "2.5"), "protocol.cycles", 14, 11, "integer");
  expect_error(cyclic("2 mm", "0"), "protocol.cycles", 14, 11, "post_cyclic_displacement");
  expect_error(cyclic("-2 mm", "3"), "protocol.amplitude", 13, 14, "-2 mm");
}

TEST(CaseFileBadInput, KeyOfTheOtherProtocolType) {
  expect_error(with_line(13, "  displacement: 2 mm\n  cycles: 3"), "protocol.cycles", 14, 3,
               "unknown key 'cycles'");
}

TEST(CaseFileBadInput, MoreStepsThanTheLimitAreRefusedBeforeAnythingRuns) {
  // 2 mm in steps of 1e-9 mm would be 2e9 steps (and as many history rows).
  expect_error(with_line(14, "step: 1e-9 mm"), "step", 14, 7, "at most 1e+06");
  // 2 mm at 4 nm, 5e5 steps, is inside the limit.
  EXPECT_NO_THROW(read_text(with_line(14, "step: 4e-6 mm")));
  // 20 cycles of 10 mm travel 800 mm: 8e5 steps of 0.001 mm are fine, 8e6 of 0.0001 mm not.
  auto with_step = [](std::string text, const std::string& step) {
    return text.replace(text.find("step: 0.02 mm"), 13, "step: " + step);
  };
  EXPECT_NO_THROW(read_text(with_step(cyclic("10 mm", "20"), "0.001 mm")));
  expect_error(with_step(cyclic("10 mm", "20"), "0.0001 mm"), "step", 15, 7, "8e+06 steps");
}

TEST(CaseFileBadInput, NotesAreText) {
  expect_error(join(base_lines()) + "notes: {a: 1}\n", "notes", 18, 8, "expected text");
}

TEST(CaseFileBadInput, MissingFile) {
  EXPECT_THROW(cases::read_case_file("/nonexistent/case.yaml"), InputError);
}

// Every case of the thesis programme reads (the models they name exist and are valid).
TEST(CaseFile, EveryThesisCaseReads) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(kSource + "/cases/thesis")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const cases::CaseDefinition c = cases::read_case_file(entry.path());
    EXPECT_EQ(c.kind, cases::CaseKind::pullout);
    EXPECT_FALSE(c.ala_coating.empty());
    EXPECT_TRUE(c.measured.peak_resistance || c.measured.critical_displacement ||
                c.measured.degradation_factor || c.measured.post_cyclic_factor ||
                c.protocol.cycles > 0);
    ++count;
  }
  EXPECT_EQ(count, 27);
}

}  // namespace
}  // namespace aspi::cases
