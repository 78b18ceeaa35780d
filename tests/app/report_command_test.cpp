// Unit tests of `aspi report` and `aspi run --report` (app/report_command.hpp), run in-process.
#include "app/report_command.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "app/cli_fixture.hpp"
#include "core/errors.hpp"
#include "core/logger.hpp"
#include "report/report_page.hpp"
#include "report/report_run_data.hpp"

namespace aspi::app {
namespace {

namespace fs = std::filesystem;

const std::string kSource = ASPI_SOURCE_DIR;

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Report : public CliFixture {
 protected:
  Report() : CliFixture("aspi_report_test_") {}
};

/// Two cycles of 1 mm and a 2 mm post-cyclic pull, with measured values: every pull-out plot.
std::string cyclic_case() {
  return "kind: pullout\n"
         "title: short cyclic <rough> & pull-out\n"
         "interface: " +
         kSource +
         "/models/interfaces/fujian_sand_rough.yaml\n"
         "pipe: {diameter: 102 mm, wall_thickness: 4 mm, density: 7930 kg/m^3}\n"
         "box: {nominal_pressure: 34 kPa}\n"
         "protocol: {type: cyclic, amplitude: 1 mm, cycles: 2, post_cyclic_displacement: 2 mm}\n"
         "step: 0.02 mm\n"
         "measured: {peak_resistance: 9.49 kN/m, degradation_factor: 0.5}\n";
}

/// The checks of a page that must open offline: no scripts, links, imports or remote sources.
void expect_self_contained(const std::string& html) {
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_EQ(html.find("@import"), std::string::npos);
  EXPECT_EQ(html.find("src="), std::string::npos);
  std::string rest = html;
  // The only "http" is the SVG namespace name, which is never fetched.
  for (std::size_t at = rest.find("xmlns=\"http://www.w3.org/2000/svg\""); at != std::string::npos;
       at = rest.find("xmlns=\"http://www.w3.org/2000/svg\""))
    rest.erase(at, 34);
  EXPECT_EQ(rest.find("http"), std::string::npos);
  EXPECT_EQ(rest.find("nan"), std::string::npos);
  EXPECT_EQ(rest.find("NaN"), std::string::npos);
}

TEST_F(Report, RunWithReportWritesACopyOfTheCaseTheInputsAndEveryPullOutPlot) {
  const fs::path file = write("cyclic.yaml", cyclic_case());
  const fs::path out = dir_ / "run";
  ASSERT_EQ(aspi({"run", file.string(), "--out", out.string(), "--report", "--quiet"}), 0)
      << log_.str();
  EXPECT_EQ(read(out / "case.yaml"), cyclic_case());
  const nlohmann::json inputs = nlohmann::json::parse(read(out / "inputs.json"));
  EXPECT_NEAR(inputs["interface"]["delta_peak_deg"].get<double>(), 37.9, 1e-9);
  EXPECT_NEAR(inputs["interface"]["delta_cs_deg"].get<double>(), 33.5, 1e-9);
  EXPECT_EQ(inputs["protocol"]["cycles"], 2);
  EXPECT_NEAR(inputs["pipe"]["diameter_mm"].get<double>(), 102.0, 1e-9);
  EXPECT_NEAR(inputs["nominal_pressure_kPa"].get<double>(), 34.0, 1e-9);
  EXPECT_GT(inputs["derived"]["k_cns_kPa_per_mm"].get<double>(), 0.0);

  const std::string html = read(out / "report.html");
  for (const char* id : {"plot-force-displacement", "plot-stress-path", "plot-contact-pressure",
                         "plot-settlement", "plot-cycle-peaks", "plot-degradation"})
    EXPECT_NE(html.find("<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"" + std::string(id) + "\""),
              std::string::npos)
        << id;
  for (const char* title :
       {"<title>Axial resistance against displacement</title>", "<title>Degradation curve",
        "<title>Contact pressure around the pipe</title>"})
    EXPECT_NE(html.find(title), std::string::npos) << title;
  EXPECT_NE(html.find("peak envelope tan(delta_peak) (37.9 deg)"), std::string::npos);
  EXPECT_NE(html.find("critical envelope tan(delta_cs) (33.5 deg)"), std::string::npos);
  EXPECT_NE(html.find("measured peak T_1"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"num\">9.49</td>"), std::string::npos);  // measured column
  EXPECT_NE(html.find("id=\"cycles-table\""), std::string::npos);
  EXPECT_NE(html.find("pipe.diameter</td><td class=\"num\">102</td><td class=\"num\">mm"),
            std::string::npos);
  // The case text and title are escaped, not taken for markup.
  EXPECT_NE(html.find("short cyclic &lt;rough&gt; &amp; pull-out"), std::string::npos);
  EXPECT_EQ(html.find("<rough>"), std::string::npos);
  EXPECT_NE(html.find("own small SVG writer"), std::string::npos);  // footer
  expect_self_contained(html);
}

TEST_F(Report, ReportCommandRewritesTheReportOfADirectShear) {
  const fs::path file =
      write("shear.yaml", "kind: direct_shear\ntitle: CNS shear\ninterface: " + kSource +
                              "/models/interfaces/fujian_sand_rough.yaml\n"
                              "normal: {type: cns, stress: 34 kPa, stiffness: 30 kPa/mm}\n"
                              "protocol: {type: monotonic, displacement: 3 mm}\nstep: 0.02 mm\n");
  const fs::path out = dir_ / "shear";
  ASSERT_EQ(aspi({"run", file.string(), "--out", out.string(), "--quiet"}), 0) << log_.str();
  EXPECT_FALSE(fs::exists(out / "report.html"));
  ASSERT_EQ(aspi({"report", out.string(), "--quiet"}), 0) << log_.str();
  const std::string html = read(out / "report.html");
  for (const char* id :
       {"plot-shear-stress", "plot-normal-displacement", "plot-stress-path", "plot-void-ratio"})
    EXPECT_NE(html.find("id=\"" + std::string(id) + "\""), std::string::npos) << id;
  EXPECT_EQ(html.find("plot-contact-pressure"), std::string::npos);
  EXPECT_NE(html.find("interface direct shear test"), std::string::npos);
  expect_self_contained(html);
  // --out puts the page elsewhere.
  const fs::path other = dir_ / "elsewhere" / "shear.html";
  ASSERT_EQ(aspi({"report", out.string(), "--out", other.string(), "--quiet"}), 0);
  EXPECT_EQ(read(other), html);
}

TEST_F(Report, AnOlderRunDirectoryWithoutInputsStillGetsItsPlots) {
  const fs::path file = write("cyclic.yaml", cyclic_case());
  const fs::path out = dir_ / "run";
  ASSERT_EQ(aspi({"run", file.string(), "--out", out.string(), "--quiet"}), 0);
  fs::remove(out / "inputs.json");
  fs::remove(out / "case.yaml");
  const report::RunData run = report::read_run_data(out);
  const std::string html = report::report_html(run);
  EXPECT_NE(html.find("has no inputs.json"), std::string::npos);
  EXPECT_NE(html.find("id=\"plot-stress-path\""), std::string::npos);
  EXPECT_EQ(html.find("peak envelope"), std::string::npos);
  EXPECT_EQ(html.find("id=\"case-yaml\""), std::string::npos);
}

TEST_F(Report, BadRunDirectoriesAreInputErrors) {
  EXPECT_EQ(aspi({"report", (dir_ / "missing").string()}), 2);
  EXPECT_NE(log_.str().find("is not a run directory"), std::string::npos) << log_.str();
  fs::create_directories(dir_ / "empty");
  EXPECT_EQ(aspi({"report", (dir_ / "empty").string()}), 2);
  EXPECT_NE(log_.str().find("summary.json: missing"), std::string::npos) << log_.str();
  fs::create_directories(dir_ / "odd");
  std::ofstream(dir_ / "odd" / "summary.json") << "{\"kind\": \"pipeline_x\"}";
  std::ofstream(dir_ / "odd" / "history.csv") << "step,displacement_mm\n0,0\n";
  EXPECT_EQ(aspi({"report", (dir_ / "odd").string()}), 2);
  EXPECT_NE(log_.str().find("no report for runs of kind 'pipeline_x'"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "odd" / "report.html"));
  EXPECT_EQ(aspi({"report"}), 2);  // RUN_DIR is required
}

TEST_F(Report, HistoryTablesAreReadStrictly) {
  const report::HistoryTable t =
      report::HistoryTable::parse("a_mm,b_kPa\n0,1.5\n2e-3,-4\n", "h.csv");
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.column("b_kPa"), (std::vector<double>{1.5, -4.0}));
  EXPECT_TRUE(t.has("a_mm"));
  EXPECT_FALSE(t.has("c"));
  EXPECT_THROW(t.column("c"), core::InputError);
  try {
    report::HistoryTable::parse("a,b\n0,1\n1,x\n", "h.csv");
    FAIL() << "a bad number must throw";
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "h.csv:3:1: key 'b': 'x' is not a finite number");
  }
  EXPECT_THROW(report::HistoryTable::parse("a,b\n0\n", "h.csv"), core::InputError);
  EXPECT_THROW(report::HistoryTable::parse("a,b\n0,nan\n", "h.csv"), core::InputError);
  EXPECT_THROW(report::HistoryTable::parse("", "h.csv"), core::InputError);
}

TEST_F(Report, EveryCommandHasHelpWithAnExample) {
  for (const char* command : {"run", "report", "validate"}) {
    testing::internal::CaptureStdout();
    EXPECT_EQ(aspi({command, "--help"}), 0) << command;
    const std::string help = testing::internal::GetCapturedStdout();
    const bool example =
        help.find("Example:\n  aspi " + std::string(command)) != std::string::npos ||
        help.find("Examples:\n  aspi " + std::string(command)) != std::string::npos;
    EXPECT_TRUE(example) << command << "\n" << help;
    EXPECT_NE(help.find("--quiet"), std::string::npos) << command;
  }
  testing::internal::CaptureStdout();
  EXPECT_EQ(aspi({"--help"}), 0);
  const std::string help = testing::internal::GetCapturedStdout();
  EXPECT_NE(help.find("aspi report runs/"), std::string::npos);
  EXPECT_NE(help.find("--report"), std::string::npos);
}

}  // namespace
}  // namespace aspi::app
