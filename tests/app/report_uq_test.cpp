// Unit tests of app/report_uq.hpp through `aspi uq --report` on a small block-PGD study: the page
// holds every figure and table by id, the limits are marked, `aspi report DIR` writes it again.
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

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class ReportUq : public CliFixture {
 protected:
  ReportUq() : CliFixture("aspi_report_uq_") {}

  /// The block-PGD case of cases/uq on 20 m elements (a sample in milliseconds) and a study of
  /// its cover and movement; `extra` is appended to the study.
  fs::path study(const std::string& sampling, const std::string& extra) {
    std::string c = read(ASPI_SOURCE_DIR "/cases/uq/block_pgd_case.yaml");
    const std::string mesh = "element_size: 2 m";
    c.replace(c.find(mesh), mesh.size(), "element_size: 20 m");
    write("case.yaml", c);
    return write("study.yaml",
                 "kind: uq_study\ncase: case.yaml\ntitle: report test\nsampling: " + sampling +
                     "\n"
                     "inputs:\n"
                     "  - {name: cover, target: 'soil_zones[0].cover', unit: m,\n"
                     "     distribution: lognormal, mean: 1.2 m, sd: 0.3 m}\n"
                     "  - {name: movement, target: loads.ground_movement.displacement,\n"
                     "     unit: m, distribution: normal, mean: 0.08 m, sd: 0.03 m}\n"
                     "limits: {tensile_strain: [0.0005, 0.0006], compressive_strain: [0.0006]}\n" +
                     extra);
  }
};

bool has_id(const std::string& html, const std::string& id) {
  return html.find("id=\"" + id + "\"") != std::string::npos;
}

/// The `<svg id=...>` element of `id`.
std::string figure(const std::string& html, const std::string& id) {
  const std::size_t at = html.find(" id=\"" + id + "\"");
  if (at == std::string::npos) return "";
  const std::size_t b = html.rfind("<svg", at);
  if (b == std::string::npos) return "";
  return html.substr(b, html.find("</svg>", b) - b);
}

TEST_F(ReportUq, StudyWithReportDrawsDistributionsInputsAndConvergence) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(aspi({"uq", study("{method: latin_hypercube, samples: 40, seed: 5}", "").string(),
                  "--out", out.string(), "--report", "-q"}),
            core::kExitOk)
      << log();
  const nlohmann::json s = nlohmann::json::parse(read(out / "summary.json"));
  EXPECT_EQ(s["kind"], "uq_study");
  EXPECT_EQ(s["finished"].get<int>(), 40);
  const std::string html = read(out / "report.html");
  for (const char* id :
       {"uq-quantities-table", "uq-exceedance-table", "plot-uq-histogram-tensile",
        "plot-uq-histogram-compressive", "plot-uq-cdf-tensile", "plot-uq-cdf-compressive",
        "uq-correlation-table", "plot-uq-tornado", "plot-uq-scatter-0", "plot-uq-scatter-1",
        "plot-uq-convergence-0", "plot-uq-convergence-1", "plot-uq-convergence-2",
        "plot-uq-convergence-3", "summary-table", "uq-study-text"})
    EXPECT_TRUE(has_id(html, id)) << id;
  EXPECT_FALSE(has_id(html, "plot-uq-sobol"));  // no sensitivity in this study
  // The strain limits are marked on the tensile histogram and CDF (in %), and the convergence
  // plots carry the Wilson band.
  for (const char* id : {"plot-uq-histogram-tensile", "plot-uq-cdf-tensile"}) {
    EXPECT_NE(figure(html, id).find("limit 0.05 %"), std::string::npos) << id;
    EXPECT_NE(figure(html, id).find("limit 0.06 %"), std::string::npos) << id;
  }
  EXPECT_NE(figure(html, "plot-uq-cdf-compressive").find("limit 0.06 %"), std::string::npos);
  EXPECT_NE(figure(html, "plot-uq-convergence-0").find("Wilson interval"), std::string::npos);
  // Both inputs drive the strain: the tornado names both.
  EXPECT_NE(figure(html, "plot-uq-tornado").find("cover_m"), std::string::npos);
  EXPECT_NE(figure(html, "plot-uq-tornado").find("movement_m"), std::string::npos);
  {  // ... on its y axis, not only in the legend
    const std::string t = figure(html, "plot-uq-tornado");
    const std::size_t at = t.find("<g class=\"y-ticks\"");
    ASSERT_NE(at, std::string::npos);
    const std::string axis = t.substr(at, t.find("</g>", at) - at);
    EXPECT_NE(axis.find(">cover_m<"), std::string::npos) << axis;
    EXPECT_NE(axis.find(">movement_m<"), std::string::npos) << axis;
  }
  for (const char* link : {"src=\"http", "href=\"http", "<script"})
    EXPECT_EQ(html.find(link), std::string::npos) << "the page must be self-contained: " << link;
  // `aspi report` on the finished directory writes the same page again.
  fs::remove(out / "report.html");
  ASSERT_EQ(aspi({"report", out.string(), "-q"}), core::kExitOk) << log();
  EXPECT_EQ(read(out / "report.html"), html);
}

TEST_F(ReportUq, SensitivityStudyDrawsTheSobolIndicesWithTheirIntervals) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(
      aspi({"uq",
            study("{method: monte_carlo, samples: 24, seed: 3}", "sensitivity: {resamples: 50}\n")
                .string(),
            "--out", out.string(), "-q"}),
      core::kExitOk)
      << log();
  ASSERT_EQ(aspi({"report", out.string(), "-q"}), core::kExitOk) << log();
  const std::string html = read(out / "report.html");
  for (const char* id :
       {"uq-sobol-table", "plot-uq-sobol", "plot-uq-histogram-tensile", "plot-uq-convergence-0"})
    EXPECT_TRUE(has_id(html, id)) << id;
  const std::string sobol = figure(html, "plot-uq-sobol");
  EXPECT_NE(sobol.find("first order"), std::string::npos);
  EXPECT_NE(sobol.find("total"), std::string::npos);
  // The table holds one row per input group with both intervals.
  const std::size_t t = html.find("id=\"uq-sobol-table\"");
  const std::string table = html.substr(t, html.find("</table>", t) - t);
  EXPECT_NE(table.find("cover"), std::string::npos);
  EXPECT_NE(table.find("movement"), std::string::npos);
}

TEST_F(ReportUq, ReportOfAStudyWithoutSamplesIsABadRunDirectory) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(aspi({"uq", study("{method: latin_hypercube, samples: 3, seed: 5}", "").string(),
                  "--out", out.string(), "-q"}),
            core::kExitOk)
      << log();
  fs::remove(out / "samples.csv");
  EXPECT_EQ(aspi({"report", out.string(), "-q"}), core::kExitInput);
  EXPECT_FALSE(fs::exists(out / "report.html"));
}

}  // namespace
}  // namespace aspi::app
