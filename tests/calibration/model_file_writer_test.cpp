// Unit tests of the calibrated model file writer: what it writes reads back as the same model.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "calibration/model_file_writer.hpp"
#include "calibration/model_parameters.hpp"
#include "cases/model_file.hpp"
#include "core/errors.hpp"
#include "io/input_node.hpp"
#include "support/scratch_dir.hpp"

namespace {

using namespace aspi;
namespace fs = std::filesystem;

/// The interface model a file defines.
drivers::InterfaceDefinition read_model(const fs::path& file) {
  return cases::read_interface_model(io::InputNode::load_file(file));
}

/// A spec named `name` whose start model is the repository's rough Fujian-sand interface.
calibration::CalibrationSpec rough_spec(const std::string& name) {
  calibration::CalibrationSpec spec;
  spec.file = "cases/calibration/test.yaml";
  spec.name = name;
  spec.title = "test";
  spec.start_model = fs::path(ASPI_SOURCE_DIR) / "models/interfaces/fujian_sand_rough.yaml";
  spec.start = read_model(spec.start_model);
  return spec;
}

/// Writes the model file of `r` as DIR/m.yaml in the folder DIR of the process's scratch folders
/// and returns its path (the caller removes the folder).
fs::path write_model(const calibration::CalibrationSpec& spec,
                     const calibration::CalibrationResult& r, const std::string& dir) {
  const fs::path out = test_support::scratch_dir(dir) / "m.yaml";
  std::ofstream(out) << calibration::model_file_text(spec, r, out);
  return out;
}

TEST(ModelFileWriter, WritesAModelThatReadsBackWithTheFittedConstants) {
  const calibration::CalibrationSpec spec = rough_spec("test_model");
  calibration::CalibrationResult r;
  r.commit = "abc123";
  r.date = "2026-12-13T00:00:00Z";
  r.fitted = spec.start;
  calibration::set_parameter(r.fitted, "delta_cs", 36.0 * M_PI / 180.0);
  calibration::set_parameter(r.fitted, "band_thickness", 4.2e-3);
  calibration::set_parameter(r.fitted, "h_hat", 12.5);
  calibration::set_parameter(r.fitted, "k_t", 1234e6);
  calibration::set_parameter(r.fitted, "n_b", 1.75);
  r.parameters.push_back({{"n_b", 1.0, 0.0, 10.0}, 1.75, 0.1});
  const fs::path out = write_model(spec, r, "aspi_model_writer_test");
  const auto d = read_model(out);
  const auto& p = d.parameters;
  const auto& q = r.fitted.parameters;
  EXPECT_NEAR(p.M_c, q.M_c, 1e-5 * q.M_c);
  EXPECT_NEAR(p.t_s, 4.2e-3, 1e-8);
  EXPECT_NEAR(p.h * p.t_s, 12.5, 1e-4);
  EXPECT_NEAR(p.k_t, 1234e6, 1e3);
  EXPECT_NEAR(p.n_b, 1.75, 1e-6);
  for (double a :
       {p.k_n / q.k_n, p.A_d / q.A_d, p.n_d / q.n_d, p.c_alpha / q.c_alpha, p.A_z / q.A_z,
        p.c_zeta / q.c_zeta, p.de_zeta / q.de_zeta, p.psi_formed / q.psi_formed, p.e_0 / q.e_0})
    EXPECT_NEAR(a, 1.0, 1e-5);
  EXPECT_DOUBLE_EQ(d.unloading_ratio, spec.start.unloading_ratio);
  const std::string provenance = io::InputNode::load_file(out).text("provenance");
  EXPECT_NE(provenance.find("abc123"), std::string::npos);
  EXPECT_NE(provenance.find("n_b 1.75 +- 0.1"), std::string::npos) << provenance;
  fs::remove_all(out.parent_path());
}

// The fit's statistics: a `fit` block after everything else, with each constant's key, value
// and sd in the key's unit and the correlation matrix; the text above it (the fitted values) is
// byte for byte what the writer writes without the statistics.
TEST(ModelFileWriter, WritesTheFitsCorrelationsAfterTheUnchangedModel) {
  const calibration::CalibrationSpec spec = rough_spec("test_model");
  calibration::CalibrationResult r;
  r.commit = "abc123";
  r.date = "2026-12-13T00:00:00Z";
  r.fitted = spec.start;
  calibration::set_parameter(r.fitted, "delta_cs", 36.0 * M_PI / 180.0);
  calibration::set_parameter(r.fitted, "h_hat", 12.5);
  calibration::set_parameter(r.fitted, "k_t", 1234e6);
  r.parameters.push_back({{"delta_cs", 0.6, 0.5, 0.7}, 36.0 * M_PI / 180.0, 0.25 * M_PI / 180.0});
  r.parameters.push_back({{"h_hat", 10.0, 1.0, 200.0}, 12.5, 0.4});
  r.parameters.push_back({{"k_t", 1e9, 1e8, 2e9}, 1234e6, std::numeric_limits<double>::infinity()});
  const fs::path plain = write_model(spec, r, "aspi_model_writer_fit_plain");
  r.fit.correlation = {{1.0, -0.62, 0.0}, {-0.62, 1.0, 0.0}, {0.0, 0.0, 1.0}};
  const fs::path out = write_model(spec, r, "aspi_model_writer_fit");
  std::ifstream a(plain), b(out);
  const std::string without((std::istreambuf_iterator<char>(a)), {});
  const std::string with((std::istreambuf_iterator<char>(b)), {});
  ASSERT_EQ(with.compare(0, without.size(), without), 0) << "the model above the block changed";
  EXPECT_EQ(with.substr(without.size(), 5), "fit:\n");
  const auto d = read_model(out);  // the reader takes the block and checks its shape
  EXPECT_NEAR(d.parameters.h * d.parameters.t_s, 12.5, 1e-4);
  const io::InputNode fit = io::InputNode::load_file(out).at("fit");
  const io::InputNode p = fit.at("parameters");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].text("key"), "friction.delta_cs");
  EXPECT_EQ(p[0].text("value"), "36 deg");
  EXPECT_EQ(p[0].text("sd"), "0.25 deg");
  EXPECT_EQ(p[1].text("key"), "cns_model.h_hat");
  EXPECT_EQ(p[1].text("sd"), "0.4");
  EXPECT_EQ(p[2].text("sd"), "none");  // not determined by the data
  EXPECT_DOUBLE_EQ(fit.at("correlation")[0][1].as_number(), -0.62);
  EXPECT_DOUBLE_EQ(fit.at("correlation")[1][0].as_number(), -0.62);
  fs::remove_all(plain.parent_path());
  fs::remove_all(out.parent_path());
}

TEST(ModelFileWriter, ReaderRefusesAFitBlockWhoseMatrixIsNotACorrelation) {
  const std::string model =
      "kind: interface\nname: x\nsoil: " ASPI_SOURCE_DIR
      "/models/soils/fujian_sand_dense.yaml\n"
      "surface: {name: s, R_max: 0.38 mm, hardness_HRA: 59}\n"
      "cns_model: {k_t: 2e4 kPa/mm, k_n: 400 kPa/mm, n_e: 1, h_hat: 59, A_d: 0.3, n_d: 20,\n"
      "  n_b: 2.4, c_alpha: 500 1/m, A_z: 0.3, c_zeta: 2e4 1/m, de_zeta: 0.18, psi_formed: 0.05,\n"
      "  band_thickness_d50: {smooth: 34, rough: 34}}\n"
      "fit:\n  parameters:\n"
      "    - {name: h_hat, key: cns_model.h_hat, value: 59, sd: 2}\n"
      "    - {name: A_d, key: cns_model.A_d, value: 0.3, sd: 0.01}\n";
  const std::string file = (fs::temp_directory_path() / "fit.yaml").string();
  EXPECT_NO_THROW(cases::read_interface_model(
      io::InputNode::from_string(model + "  correlation: [[1, 0.5], [0.5, 1]]\n", file)));
  EXPECT_THROW(cases::read_interface_model(io::InputNode::from_string(
                   model + "  correlation: [[1, 0.5], [0.4, 1]]\n", file)),
               core::InputError);
  EXPECT_THROW(cases::read_interface_model(io::InputNode::from_string(
                   model + "  correlation: [[1, 1.5], [1.5, 1]]\n", file)),
               core::InputError);
  EXPECT_THROW(cases::read_interface_model(
                   io::InputNode::from_string(model + "  correlation: [[1, 0.5]]\n", file)),
               core::InputError);
}

// Suction constants: a retention curve fitted to the DEM and a fitted de_Gamma_s are soil
// constants, so the soil is written inline with them; kappa_int and the pendular bridges'
// c_s, h_b and t_b go to `unsaturated:`.
TEST(ModelFileWriter, WritesTheSuctionConstantsWithAnInlineSoil) {
  const calibration::CalibrationSpec spec = rough_spec("test_suction");
  calibration::CalibrationResult r;
  r.fitted = spec.start;
  r.fitted.parameters.swrc = {1.25e-4, 2.7, 1.0 - 1.0 / 2.7};
  r.retention.curve = r.fitted.parameters.swrc;
  r.retention.points = {{50e3, 0.04, 0.03, 0.05}, {1e6, 2.4e-4, 2e-4, 4e-4}};
  calibration::set_parameter(r.fitted, "kappa_int", 0.58);
  calibration::set_parameter(r.fitted, "de_Gamma_s", 0.071);
  r.parameters.push_back({{"kappa_int", 0.6, 0.02, 5.0}, 0.58, 0.004});
  r.parameters.push_back({{"de_Gamma_s", 0.05, 0.0, 0.5}, 0.071, 0.002});
  calibration::set_parameter(r.fitted, "c_s", 3.03e3);
  calibration::set_parameter(r.fitted, "h_b", 1.52);
  calibration::set_parameter(r.fitted, "t_b", 0.0815);
  r.parameters.push_back({{"c_s", 2e3, 0.0, 20e3}, 3.03e3, 0.9e3});
  r.parameters.push_back({{"h_b", 2.0, 0.0, 20.0}, 1.52, 0.12});
  r.parameters.push_back({{"t_b", 0.1, 0.0, 1.0}, 0.0815, 0.004});
  const fs::path out = write_model(spec, r, "aspi_model_writer_suction");
  const auto d = read_model(out);
  const auto& p = d.parameters;
  EXPECT_NEAR(p.swrc.a, 1.25e-4, 1e-9);
  EXPECT_NEAR(p.swrc.n, 2.7, 1e-5);
  EXPECT_NEAR(p.swrc.m, 1.0 - 1.0 / 2.7, 1e-5);
  EXPECT_NEAR(p.kappa_int, 0.58, 1e-6);
  EXPECT_NEAR(p.de_Gamma_s, 0.071, 1e-6);
  EXPECT_NEAR(p.c_s, 3.03e3, 1e-3);
  EXPECT_NEAR(p.h_b, 1.52, 1e-6);
  EXPECT_NEAR(p.t_b, 0.0815, 1e-6);
  EXPECT_NEAR(p.e_Gamma, spec.start.parameters.e_Gamma, 1e-9);  // the rest of the soil is kept
  EXPECT_NEAR(p.e_0, spec.start.parameters.e_0, 1e-9);
  EXPECT_NEAR(d.soil.d50, spec.start.soil.d50, 1e-12);
  fs::remove_all(out.parent_path());
}

// A start model whose soil is written inline (the pendular set) keeps it inline, as a block
// mapping under `soil:`, when the calibration changed no soil constant (this wrote malformed YAML
// once: the flow-style copy came out in block style on the `soil:` line).
TEST(ModelFileWriter, KeepsAnInlineSoilOfTheStartModel) {
  calibration::CalibrationSpec spec = rough_spec("test_inline_soil");
  spec.start_model =
      fs::path(ASPI_SOURCE_DIR) / "models/interfaces/fujian_sand_rough_dem_pendular.yaml";
  spec.start = read_model(spec.start_model);
  calibration::CalibrationResult r;
  r.fitted = spec.start;
  calibration::set_parameter(r.fitted, "c_alpha", 800.0);
  r.parameters.push_back({{"c_alpha", 500.0, 10.0, 1e5}, 800.0, 30.0});
  const fs::path out = write_model(spec, r, "aspi_model_writer_inline");
  const auto d = read_model(out);
  EXPECT_NEAR(d.parameters.c_alpha, 800.0, 1e-6);
  EXPECT_EQ(d.soil.name, spec.start.soil.name);
  EXPECT_NEAR(d.soil.d50, spec.start.soil.d50, 1e-12);
  EXPECT_NEAR(d.parameters.swrc.a, spec.start.parameters.swrc.a,
              1e-6 * spec.start.parameters.swrc.a);
  EXPECT_NEAR(d.parameters.t_b, spec.start.parameters.t_b, 1e-6);
  fs::remove_all(out.parent_path());
}

}  // namespace
