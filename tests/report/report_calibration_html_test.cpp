// Unit tests of report/report_calibration_html.hpp: calibration.md and its plots as one HTML page.
#include "report/report_calibration_html.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/errors.hpp"
#include "report/report_page.hpp"

namespace aspi::report {
namespace {

namespace fs = std::filesystem;

const char* const kMarkdown = R"(# Calibration: sand on <rough> steel

Spec `spec.yaml`, fit: 12 model
evaluations.

## Fitted parameters

| parameter | start | fitted |
|---|---|---|
| delta_cs | 33.5 | 38.1 |
| n_b | 2 | 2.41 |

Parameters the data do not constrain:
- k_t: pinned at its upper bound

## Curves

### cnl_34

![cnl_34 tau](plots/cnl_34_tau.svg)
![cnl_34 dilation](plots/cnl_34_dilation.svg)
)";

class CalibrationHtml : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("aspi_cal_html_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "plots");
    std::ofstream(dir_ / "calibration.md") << kMarkdown;
    for (const char* k : {"tau", "dilation"})
      std::ofstream(dir_ / "plots" / (std::string("cnl_34_") + k + ".svg"))
          << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg id=\"plot-" << k << "\"><title>" << k
          << "</title></svg>\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(CalibrationHtml, HoldsTablesSectionsAndInlinePlots) {
  ASSERT_TRUE(is_calibration_directory(dir_));
  const std::string page = calibration_report_html(dir_);
  EXPECT_TRUE(has(page, "sand on &lt;rough&gt; steel")) << "title escaped";
  EXPECT_TRUE(has(page, "<p>Spec spec.yaml, fit: 12 model evaluations.</p>")) << page;
  EXPECT_TRUE(has(page, "<section id=\"calibration-fitted-parameters\"><h2>Fitted parameters"));
  EXPECT_TRUE(has(page, "<th>parameter</th><th>start</th><th>fitted</th>")) << page;
  EXPECT_TRUE(has(page, "<td>delta_cs</td><td class=\"num\">33.5</td>")) << page;
  EXPECT_FALSE(has(page, "|---")) << "separator row dropped";
  EXPECT_TRUE(has(page, "k_t: pinned at its upper bound"));
  EXPECT_TRUE(has(page, "<svg id=\"plot-tau\"><title>tau</title></svg>"));
  EXPECT_TRUE(has(page, "<svg id=\"plot-dilation\">"));
  EXPECT_FALSE(has(page, "<?xml")) << "the plots' XML declarations stay out of the page";
  EXPECT_FALSE(has(page, "http://")) << "no network resources";
}

TEST_F(CalibrationHtml, ReportCommandWritesItForACalibrationDirectory) {
  const fs::path file = write_report(dir_);
  EXPECT_EQ(file, dir_ / "report.html");
  std::ifstream in(file);
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(has(page, "<svg id=\"plot-tau\">"));
}

TEST_F(CalibrationHtml, AMissingPlotIsAnInputError) {
  fs::remove(dir_ / "plots" / "cnl_34_tau.svg");
  EXPECT_THROW(calibration_report_html(dir_), core::InputError);
  fs::remove(dir_ / "calibration.md");
  EXPECT_FALSE(is_calibration_directory(dir_));
}

}  // namespace
}  // namespace aspi::report
