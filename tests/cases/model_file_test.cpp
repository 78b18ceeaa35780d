// Unit tests of the interface model reader: the roughness law, the hardness rule, n_b: auto.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "cases/model_file.hpp"
#include "core/errors.hpp"
#include "drivers/direct_shear.hpp"
#include "interface/cns_interface_model.hpp"

namespace {

using namespace aspi;

const std::string kModels = std::string(ASPI_SOURCE_DIR) + "/models/";

/// An interface mapping on the Fujian sand with a given surface and optional friction block.
std::string surface_yaml(const std::string& R_max, double hra, const std::string& friction) {
  return "kind: interface\nname: test\nsoil: " + kModels + "soils/fujian_sand_dense.yaml\n" +
         "surface: {name: test, R_max: " + R_max + ", hardness_HRA: " + std::to_string(hra) +
         "}\n" + friction +
         "cns_model:\n  k_t: 200 kPa/mm\n  k_n: 400 kPa/mm\n  n_e: 1.0\n  h_hat: 6\n  A_d: 1.0\n"
         "  n_d: 2.0\n  n_b: 1.5\n  c_alpha: 500 1/m\n  A_z: 0.3\n  c_zeta: 20000 1/m\n"
         "  de_zeta: 0.18\n  psi_formed: 0.05\n  band_thickness_d50: {smooth: 7, rough: 18}\n";
}

TEST(InterfaceModelFile, FrictionFromTheRoughnessLawWhenNotMeasured) {
  // R_max 0.015 mm on d50 0.375 mm: R_n 0.04, f_R = 1.13 + 0.2 ln 0.04 = 0.486.
  const auto d = cases::read_interface_model(
      io::InputNode::from_string(surface_yaml("0.015 mm", 59.0, ""), "inline.yaml"));
  const double f_R = 1.13 + 0.2 * std::log(0.04);
  EXPECT_NEAR(d.R_n, 0.04, 1e-12);
  EXPECT_NEAR(d.delta_peak, f_R * 39.6 * M_PI / 180.0, 1e-9);
  EXPECT_NEAR(d.delta_cs, f_R * 32.8 * M_PI / 180.0, 1e-9);
  EXPECT_NEAR(d.parameters.M_c, std::tan(d.delta_cs), 1e-12);
}

TEST(InterfaceModelFile, SoftCoatingBehavesAsRough) {
  // The same smooth profile, once hard (59 HRA) and once below the critical 35 HRA.
  const auto hard = cases::read_interface_model(
      io::InputNode::from_string(surface_yaml("0.003 mm", 59.0, ""), "hard.yaml"));
  const auto soft = cases::read_interface_model(
      io::InputNode::from_string(surface_yaml("0.003 mm", 32.6, ""), "soft.yaml"));
  EXPECT_DOUBLE_EQ(hard.roughness_share, 0.0);
  EXPECT_DOUBLE_EQ(soft.roughness_share, 1.0);
  EXPECT_GT(soft.delta_peak, hard.delta_peak + 15.0 * M_PI / 180.0);
  EXPECT_GT(soft.parameters.t_s, 2.0 * hard.parameters.t_s);  // thicker band when rough
}

TEST(InterfaceModelFile, AutoPeakSensitivityReproducesTheMeasuredPeak) {
  const auto d = cases::read_interface_model(
      io::InputNode::load_file(kModels + "interfaces/fujian_sand_rough.yaml"));
  const interface::CnsInterfaceModel model(d.parameters);
  drivers::DirectShearSetup setup;
  setup.sigma_n0 = 34e3;
  setup.protocol.monotonic_displacement = 12e-3;
  setup.du = 10e-6;
  double peak = 0.0;
  for (const auto& r : drivers::run_direct_shear(model, setup)) peak = std::max(peak, r.tau);
  EXPECT_NEAR(std::atan(peak / 34e3), 37.9 * M_PI / 180.0, 1e-3);
}

TEST(InterfaceModelFile, AutoPeakSensitivityOutOfReachIsAnInputErrorAtTheKey) {
  // The dense sand made very loose (I_D 5 %: state parameter above 0 at 34 kPa, so the peak
  // sensitivity lowers the peak), a 60 deg peak over a 33.5 deg critical state: the bracket of
  // the root grows to the top of the key's range [0, 20] without reaching it: bad input at n_b.
  std::ifstream dense(kModels + "soils/fujian_sand_dense.yaml");
  std::string soil((std::istreambuf_iterator<char>(dense)), std::istreambuf_iterator<char>());
  soil.replace(soil.find("relative_density: 0.85"), 22, "relative_density: 0.05");
  const std::filesystem::path loose = std::filesystem::temp_directory_path() /
                                      ("aspi_loose_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(loose) << soil;
  std::string yaml =
      surface_yaml("0.38 mm", 59.0, "friction: {delta_peak: 60 deg, delta_cs: 33.5 deg}\n");
  yaml.replace(yaml.find(kModels + "soils/fujian_sand_dense.yaml"),
               (kModels + "soils/fujian_sand_dense.yaml").size(), loose.string());
  yaml.replace(yaml.find("n_b: 1.5"), 8, "n_b: auto");
  try {
    cases::read_interface_model(io::InputNode::from_string(yaml, "steep.yaml"));
    ADD_FAILURE() << "expected an InputError";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.key(), "cns_model.n_b") << e.what();
    EXPECT_NE(std::string(e.what()).find("steep.yaml:13:8:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no n_b in [0, 20] reaches delta_peak"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(loose);
}

TEST(InterfaceModelFile, UnknownCnsKeyIsAnInputError) {
  std::string yaml = surface_yaml("0.38 mm", 59.0, "");
  yaml += "  h_hatt: 3\n";
  try {
    cases::read_interface_model(io::InputNode::from_string(yaml, "typo.yaml"));
    FAIL() << "expected an InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("h_hatt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("typo.yaml:"), std::string::npos) << e.what();
  }
}

}  // namespace
