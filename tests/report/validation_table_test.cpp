// Unit tests of report/validation_table.hpp: case selection, RMSE of T/(pi D), JSON and text.
#include "report/validation_table.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace aspi::report {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

ValidationTable two_tests() {
  ValidationTable t;
  t.dry.tests = {{"a", 0.1, 10e3, 11e3, 5e3, 12e3}, {"b", 0.2, 20e3, 19e3, 10e3, 20e3}};
  t.dry.rmse_aspi = rmse_normalised(t.dry.tests, &ValidationTest::aspi);
  t.dry.rmse_ala2001 = rmse_normalised(t.dry.tests, &ValidationTest::ala2001);
  t.dry.rmse_thesis = rmse_normalised(t.dry.tests, &ValidationTest::thesis);
  return t;
}

TEST(ValidationTable, RmseOfResistancePerPerimeter) {
  const ValidationTable t = two_tests();
  const double a = 1e3 / (kPi * 0.1), b = -1e3 / (kPi * 0.2);
  EXPECT_NEAR(t.dry.rmse_aspi, std::sqrt((a * a + b * b) / 2.0), 1e-9);
  EXPECT_NEAR(t.dry.rmse_thesis, 2e3 / (kPi * 0.1) / std::sqrt(2.0), 1e-9);
  EXPECT_DOUBLE_EQ(rmse_normalised({}, &ValidationTest::aspi), 0.0);
}

TEST(ValidationTable, JsonHasTheDocumentedShape) {
  const nlohmann::json j = validation_json(two_tests());
  const auto& dry = j.at("sets").at("dry");
  EXPECT_NEAR(dry.at("rmse_kPa").at("aspi").get<double>(), two_tests().dry.rmse_aspi / 1e3, 1e-12);
  ASSERT_EQ(dry.at("tests").size(), 2u);
  EXPECT_EQ(dry.at("tests")[1].at("name"), "b");
  EXPECT_DOUBLE_EQ(dry.at("tests")[1].at("measured_kN_per_m").get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(dry.at("tests")[1].at("ala2001_kN_per_m").get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(dry.at("tests")[1].at("thesis_kN_per_m").get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(dry.at("tests")[1].at("aspi_kN_per_m").get<double>(), 19.0);
  EXPECT_TRUE(j.at("sets").at("unsaturated").at("tests").empty());
  EXPECT_TRUE(j.at("sets").at("unsaturated").at("rmse_kPa").empty());
}

TEST(ValidationTable, TextListsEveryTestAndTheRmse) {
  const std::string text = validation_text(two_tests());
  EXPECT_NE(text.find("measured"), std::string::npos);
  EXPECT_NE(text.find("ALA 2001"), std::string::npos);
  EXPECT_NE(text.find("  a "), std::string::npos);
  EXPECT_NE(text.find("RMSE of T/(pi D), kPa"), std::string::npos);
  EXPECT_NE(text.find("(no case with a measured peak)"), std::string::npos);
}

TEST(ValidationTable, SelectsTheThesisCasesWithAMeasuredPeak) {
  const auto files = validation_case_files(fs::path(ASPI_SOURCE_DIR) / "cases/thesis");
  std::vector<std::string> names;
  for (const auto& f : files) names.push_back(f.stem().string());
  EXPECT_EQ(names, (std::vector<std::string>{"pullout_rough_17", "pullout_rough_34",
                                             "pullout_rough_50", "unsat_P17W14", "unsat_P17Wsat"}));
}

TEST(ValidationTable, KeepsUnparsableFilesSoTheirErrorIsReported) {
  const fs::path dir = fs::temp_directory_path() / ("aspi_vt_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "broken.yaml") << "measured: [unclosed\n";
  std::ofstream(dir / "no_peak.yaml") << "kind: pullout\nmeasured: {critical_displacement: 1 mm}\n";
  std::ofstream(dir / "notes.txt") << "not a case\n";
  const auto files = validation_case_files(dir);
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].filename(), "broken.yaml");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace aspi::report
