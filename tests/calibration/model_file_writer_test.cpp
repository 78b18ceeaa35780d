// Unit tests of the calibrated model file writer: what it writes reads back as the same model.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "calibration/model_file_writer.hpp"
#include "calibration/model_parameters.hpp"
#include "io/input_node.hpp"

namespace {

using namespace aspi;
namespace fs = std::filesystem;

/// The interface model a file defines.
drivers::InterfaceDefinition read_model(const fs::path& file) {
  return drivers::read_interface_model(io::InputNode::load_file(file));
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

/// Writes the model file of `r` as DIR/m.yaml in a fresh folder DIR under the temporary directory
/// and returns its path (the caller removes the folder).
fs::path write_model(const calibration::CalibrationSpec& spec,
                     const calibration::CalibrationResult& r, const std::string& dir) {
  const fs::path out = fs::temp_directory_path() / dir / "m.yaml";
  fs::create_directories(out.parent_path());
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
