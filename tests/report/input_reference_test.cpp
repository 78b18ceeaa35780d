// Unit tests of report/input_reference.hpp: docs/input_reference.md is the generated one, and every
// key the schemas document is one a reader accepts (read all of cases/, models/ and variants).
#include "report/input_reference.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "cases/calibration_spec_reader.hpp"
#include "cases/case_file.hpp"
#include "cases/model_file.hpp"
#include "cases/pipeline_case.hpp"
#include "io/input_node.hpp"
#include "support/scratch_dir.hpp"
#include "uq/study.hpp"

namespace aspi::report {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = ASPI_SOURCE_DIR;

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> yaml_files(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(InputReference, DocsHoldTheGeneratedReference) {
  const fs::path file = kSource / "docs" / "input_reference.md";
  const std::string doc = read_text(file);
  const auto block = generated_reference(doc);
  ASSERT_TRUE(block.has_value()) << file.string() << " has no lines '" << kReferenceBegin
                                 << "' and '" << kReferenceEnd << "'";
  EXPECT_TRUE(*block == input_reference_markdown())
      << "docs/input_reference.md differs from `aspi keys`; regenerate it with\n  "
      << ASPI_BINARY_DIR << "/aspi keys --doc " << file.string();
}

TEST(InputReference, BlockRoundTripsAndNeedsMarkers) {
  const std::string doc =
      std::string("intro\n") + kReferenceBegin + "\nold\n" + kReferenceEnd + "\ntail\n";
  EXPECT_EQ(generated_reference(doc).value(), "old\n");
  const std::string updated = with_generated_reference(doc, "| new |\n");
  EXPECT_EQ(updated,
            std::string("intro\n") + kReferenceBegin + "\n| new |\n" + kReferenceEnd + "\ntail\n");
  EXPECT_EQ(generated_reference(updated).value(), "| new |\n");
  EXPECT_EQ(with_generated_reference(updated, "old\n"), doc);
  EXPECT_FALSE(generated_reference("no markers\n").has_value());
  EXPECT_THROW(with_generated_reference("no markers\n", "x"), std::invalid_argument);
}

TEST(InputReference, KindsSelectSchemas) {
  std::set<std::string> ids;
  for (const io::InputSchema* s : input_schemas()) EXPECT_TRUE(ids.insert(s->id()).second);
  EXPECT_EQ(ids, (std::set<std::string>{"case", "soil", "interface", "pipeline", "calibration",
                                        "uq_study"}));
  const std::string pipeline = input_reference_markdown({"pipeline"});
  EXPECT_EQ(pipeline.rfind("### Pipeline cases", 0), 0u);
  EXPECT_NE(pipeline.find("`soil_zones[].axial.z50`"), std::string::npos);
  EXPECT_EQ(pipeline.find("`protocol.amplitude`"), std::string::npos);
  EXPECT_THROW(input_reference_markdown({"pipe"}), std::invalid_argument);
}

// --- every documented key is accepted by its reader ----------------------------------------

/// Variants that the files of cases/ and models/ do not use.
const char* const kDirectShearCns = R"(kind: direct_shear
title: CNS direct shear
interface: ../models/interfaces/fujian_sand_smooth.yaml
normal: {type: cns, stress: 34 kPa, stiffness: 50 kPa/mm}
protocol: {type: monotonic, displacement: 1 mm}
step: 0.05 mm
measured: {peak_shear_stress: 20 kPa, peak_friction_angle: 30 deg, degree_of_saturation: 0,
           source: test}
notes: none
)";

/// A pipeline whose pieces are swapped in by the variants below.
std::string pipeline_case(const std::string& steel, const std::string& extra_root,
                          const std::string& loads) {
  return "kind: pipeline\n"
         "title: schema coverage\n"
         "notes: none\n"
         "pipe: {diameter: 323.9 mm, wall_thickness: 9.5 mm, youngs_modulus: 207 GPa,\n"
         "       poisson_ratio: 0.3, thermal_expansion: 11.7e-6 1/K, density: 7850 kg/m^3,\n"
         "       contents_weight: 0.1 kN/m, steel: " +
         steel +
         "}\n"
         "element_size: 10 m\n" +
         extra_root +
         "soil_zones:\n"
         "  - {from: 0 m, cover: 1.2 m, unit_weight: 18 kN/m^3, friction_angle: 35 deg,\n"
         "     axial: {law: linear, stiffness: 1 MPa}, lateral: {law: linear, stiffness: 1 MPa},\n"
         "     vertical: {law: ala_hyperbolic}, notes: a}\n"
         "  - {from: 20 m, cover: 1.2 m, unit_weight: 18 kN/m^3, undrained_strength: 20 kPa,\n"
         "     axial: {law: tz_simple1, type: 1, t_ult: 10 kN/m, z50: 2 mm},\n"
         "     lateral: {law: ala_bilinear}, vertical: {law: linear, stiffness: 1 MPa}}\n"
         "  - {from: 40 m, cover: 1.2 m, unit_weight: 18 kN/m^3, friction_angle: 35 deg,\n"
         "     axial: {law: tz_simple1, type: 2, coating: concrete, K0: 0.5, z50: 2 mm},\n"
         "     lateral: {law: ala_hyperbolic}, vertical: {law: ala_bilinear}}\n"
         "loads:\n" +
         loads;
}

const char* const kAllPatterns = R"(  stages:
    - {name: heat, temperature_change: 20 K, pressure: 1 MPa, ground_factor: 1, steps: 2}
  ground_movement:
    - {type: longitudinal_block, start: 10 m, length: 10 m, displacement: 1 mm, notes: a}
    - {type: longitudinal_ramp, start: 10 m, length: 10 m, displacement: 1 mm}
    - {type: longitudinal_sinusoidal, start: 10 m, length: 10 m, displacement: 1 mm,
       shape: half_sine}
    - {type: transverse_block, start: 10 m, width: 10 m, direction: lateral, displacement: 1 mm}
    - {type: transverse_distributed, start: 10 m, width: 10 m, direction: vertical,
       displacement: 1 mm, shape: one_minus_cosine}
    - {type: transverse_step, chainage: 30 m, direction: lateral, displacement: 1 mm}
    - {type: fault_crossing, chainage: 30 m, offset: 1 mm, crossing_angle: 60 deg, width: 4 m,
       vertical_offset: 1 mm}
    - {type: table, direction: axial, chainage: [0 m, 60 m], load_factor: [0, 1],
       displacement: [[0 mm, 0 mm], [1 mm, 2 mm]]}
  history:
    notes: a
    cycles: {count: 2, temperature_low: 0 K, temperature_high: 40 K, pressure_low: 0 MPa,
             pressure_high: 1 MPa, steps_heat: 2, steps_cool: 2, steps_hold: 1}
)";

const char* const kTableHistory = R"(  stages:
    - {temperature_change: 10 K}
  history:
    table: {rows: [[1 h, 20 K, 1 MPa], [2 h, 0 K, 1 MPa]], steps: 2, notes: a}
)";

const char* const kOtherRoot = R"(geometry: nonlinear
alignment:
  - [0 m, 0 m, -1.2 m]
  - {x: 30 m, y: 0 m, z: -1.2 m, bend_radius: 100 m}
  - {x: 60 m, y: 5 m, z: -1.2 m}
ends:
  start: {ux: fixed, uy: free, uz: fixed, rx: fixed, ry: free, rz: free}
  end: {ux: 1 mm, uy: fixed, uz: fixed, rx: 0 deg, ry: free, rz: free}
output: {profiles: every_n_steps, profiles_every: 2, vtu: final, ratcheting_ratio: 0.1,
         ratcheting_floor: 0.02 mm}
strain_limits: {tensile: 2 %, compressive: 0.5 %, yield_strength: 448 MPa}
petsc_options: {snes_rtol: 1e-8}
)";

const char* const kGroundStage = R"(  stages:
    - {name: move, ground_factor: 1, steps: 2}
)";

/// A study with every marginal and the optional keys (read, not run).
const char* const kStudyVariants = R"(kind: uq_study
title: schema coverage
case: block_pgd_case.yaml
sampling: {method: monte_carlo, samples: 4, seed: 2}
confidence: 0.9
inputs:
  - {name: a, target: 'soil_zones[0].cover', unit: m, distribution: normal, mean: 1 m, sd: 0.1 m}
  - {name: b, target: 'soil_zones[0].unit_weight', unit: kN/m^3, distribution: uniform,
     lower: 17 kN/m^3, upper: 19 kN/m^3}
  - {name: c, target: 'soil_zones[0].friction_angle', unit: deg, distribution: truncated_normal,
     mu: 36 deg, sigma: 1 deg, lower: 30 deg, upper: 40 deg}
correlations:
  - {between: [a, b], value: 0.2}
interface_parameters:
  - zones: [0]
    parameters:
      - {name: d, key: friction.delta_cs, unit: deg, sd: 0.2 deg, lower: 30 deg, upper: 40 deg}
      - {name: e, key: cns_model.A_d, sd: 0.01}
    correlation: [[1, 0.3], [0.3, 1]]
fields:
  - {name: f, zone: 0, key: cover, unit: m, distribution: lognormal, mean: 1.2 m, sd: 0.1 m,
     covariance: squared_exponential, correlation_length: 50 m, segment_length: 25 m,
     energy: 0.95}
limits: {tensile_strain: [0.002], compressive_strain: [0.003]}
sensitivity: {resamples: 50}
)";

TEST(InputReference, EveryDocumentedKeyIsAcceptedByItsReader) {
  for (const io::InputSchema* s : input_schemas())
    for (const io::InputSection& sec : s->sections()) sec.reset_usage();

  for (const char* folder : {"models/soils", "models/interfaces"})
    for (const fs::path& f : yaml_files(kSource / folder)) {
      const io::InputNode n = io::InputNode::load_file(f);
      if (n.text("kind") == "soil")
        cases::read_soil(n);
      else
        cases::read_interface_model(n);
    }
  for (const fs::path& f : yaml_files(kSource / "cases/thesis")) cases::read_case_file(f);
  for (const fs::path& f : yaml_files(kSource / "cases/pipeline"))
    cases::read_pipeline_case_file(f);
  for (const fs::path& dir : cases::calibration_spec_folders(kSource))
    for (const fs::path& f : yaml_files(dir))
      cases::read_calibration_spec(f, kSource / "dem_reference/results/calibration");

  const std::string cases = (kSource / "cases" / "x.yaml").string();
  cases::read_case(io::InputNode::from_string(kDirectShearCns, cases));
  const std::string elastic = "{law: elastic}";
  const std::string bilinear =
      "{law: bilinear, yield_strength: 448 MPa, ultimate_strength: 531 MPa, uniform_strain: "
      "0.05, fibres: 16}";
  const std::string ramberg =
      "{law: ramberg_osgood, yield_strength: 448 MPa, ultimate_strength: 531 MPa, exponent: 15}";
  cases::read_pipeline_case(
      io::InputNode::from_string(pipeline_case(elastic, "length: 60 m\n", kAllPatterns), cases));
  cases::read_pipeline_case(
      io::InputNode::from_string(pipeline_case(bilinear, "length: 60 m\n", kTableHistory), cases));
  cases::read_pipeline_case(
      io::InputNode::from_string(pipeline_case(ramberg, kOtherRoot, kGroundStage), cases));

  // The `fit` block aspi calibrate appends (no shipped model has one yet).
  cases::read_interface_model(io::InputNode::from_string(
      "kind: interface\nname: x\nsoil: ../soils/fujian_sand_dense.yaml\n"
      "surface: {name: s, R_max: 0.38 mm, hardness_HRA: 59}\n"
      "cns_model: {k_t: 2e4 kPa/mm, k_n: 400 kPa/mm, n_e: 1, h_hat: 59, A_d: 0.3, n_d: 20,\n"
      "  n_b: 2.4, c_alpha: 500 1/m, A_z: 0.3, c_zeta: 2e4 1/m, de_zeta: 0.18, psi_formed: 0.05,\n"
      "  band_thickness_d50: {smooth: 34, rough: 34}}\n"
      "fit:\n  source: test\n  parameters:\n"
      "    - {name: h_hat, key: cns_model.h_hat, value: 59, sd: 2}\n"
      "  correlation: [[1]]\n",
      (kSource / "models/interfaces/x.yaml").string()));
  for (const fs::path& f : yaml_files(kSource / "cases/uq"))
    if (io::InputNode::load_file(f).text("kind") == "uq_study") uq::read_study_file(f);
  // The marginals and keys the shipped studies leave out.
  uq::read_study(
      io::InputNode::from_string(kStudyVariants, (kSource / "cases/uq/x.yaml").string()));

  // dem.numerics, which the stored specs leave at its defaults.
  const fs::path spec = test_support::scratch_dir("schema_coverage") / "spec.yaml";
  {
    std::ifstream in(kSource / "cases/calibration/fujian_sand_rough.yaml");
    std::ofstream out(spec);
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("start_model:", 0) == 0)
        line = "start_model: " + (kSource / "models/interfaces/fujian_sand_rough.yaml").string();
      if (line.rfind("model_out:", 0) == 0) continue;
      out << line << "\n";
      if (line.rfind("dem:", 0) == 0)
        out << "  numerics: {damping: 0.2, gravity: 9.81 m/s^2, time_step_factor: 1}\n";
    }
  }
  cases::read_calibration_spec(spec, kSource / "dem_reference/results/calibration");
  fs::remove(spec);

  std::string missing;
  for (const io::InputSchema* s : input_schemas())
    for (const io::InputSection& sec : s->sections())
      for (const std::string& k : sec.never_accepted())
        missing += "\n  " + s->id() + ": " + (sec.path().empty() ? "" : sec.path() + ".") + k;
  EXPECT_TRUE(missing.empty()) << "documented keys no reader accepted:" << missing;
}

}  // namespace
}  // namespace aspi::report
