// Unit tests of app/report_pipeline.hpp through `aspi run --report` on a short cycling pipeline:
// the page holds the plots by id, the summary the cycles; `aspi report` rewrites it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_fixture.hpp"
#include "core/errors.hpp"

namespace aspi::app {
namespace {

namespace fs = std::filesystem;

/// 200 m of pipe on ALA springs, pressurised, then three heat-cool cycles: runs in a second.
const char* const kCase =
    "kind: pipeline\n"
    "title: short cycling pipe\n"
    "pipe: {diameter: 323.9 mm, wall_thickness: 9.5 mm, youngs_modulus: 207 GPa,\n"
    "       poisson_ratio: 0.3, thermal_expansion: 11.7e-6 1/K, density: 7850 kg/m^3}\n"
    "length: 200 m\n"
    "element_size: 10 m\n"
    "soil_zones:\n"
    "  - from: 0 m\n"
    "    cover: 1.2 m\n"
    "    unit_weight: 18 kN/m^3\n"
    "    friction_angle: 36 deg\n"
    "    axial: {law: ala_bilinear, coating: fusion_bonded_epoxy, slip_displacement: 3 mm}\n"
    "    lateral: {law: ala_bilinear}\n"
    "    vertical: {law: ala_bilinear}\n"
    "strain_limits: {tensile: 2 %}\n"
    "output: {profiles: cycle_ends, vtu: final}\n"
    "loads:\n"
    "  stages:\n"
    "    - {name: pressurise, pressure: 10 MPa, steps: 2}\n"
    "  history:\n"
    "    cycles: {count: 3, temperature_high: 60 K, steps_heat: 3, steps_cool: 3}\n";

class ReportPipeline : public CliFixture {
 protected:
  ReportPipeline() : CliFixture("aspi_report_pipeline_") {}
};

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_F(ReportPipeline, RunWithReportDrawsEveryPipelinePlot) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(
      aspi({"run", write("cyc.yaml", kCase).string(), "--out", out.string(), "--report", "-q"}),
      core::kExitOk)
      << log();
  const nlohmann::json s = nlohmann::json::parse(read(out / "summary.json"));
  ASSERT_EQ(s["cycles"].size(), 3u);
  EXPECT_EQ(s["cycle_count"].get<int>(), 3);
  EXPECT_TRUE(s["cyclic_response"] == "shakedown" || s["cyclic_response"] == "ratcheting");
  EXPECT_TRUE(s["strain_checks"].contains("tensile_utilisation"));
  EXPECT_EQ(s["vtu_files"].get<int>(), 1);
  EXPECT_TRUE(fs::exists(out / "pipeline.pvd"));
  EXPECT_TRUE(fs::exists(out / "envelopes.csv"));
  const std::string html = read(out / "report.html");
  for (const char* id :
       {"plot-axial-force", "plot-axial-strain", "plot-axial-displacement", "plot-ground-movement",
        "plot-utilisation", "plot-history", "plot-cycle-strain", "plot-cycle-force",
        "plot-cycle-walking", "cycles-table", "strain-checks-table", "inputs-table"})
    EXPECT_NE(html.find("id=\"" + std::string(id) + "\""), std::string::npos) << id;
  for (const char* link : {"src=\"http", "href=\"http", "<script"})
    EXPECT_EQ(html.find(link), std::string::npos) << "the page must be self-contained: " << link;
  // `aspi report` on the finished directory writes the same page again.
  fs::remove(out / "report.html");
  ASSERT_EQ(aspi({"report", out.string(), "-q"}), core::kExitOk) << log();
  EXPECT_NE(read(out / "report.html").find("plot-cycle-walking"), std::string::npos);
}

}  // namespace
}  // namespace aspi::app
