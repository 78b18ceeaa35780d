// Validate: the thesis pull-out programme (cases/thesis) against its measured targets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cases/case_runner.hpp"
#include "cases/model_file.hpp"
#include "io/input_node.hpp"
#include "report/validation_document.hpp"
#include "report/validation_table.hpp"

namespace aspi::report {
namespace {

namespace fs = std::filesystem;

const fs::path kThesis = fs::path(ASPI_SOURCE_DIR) / "cases" / "thesis";

/// The model the rough-pipe cases run with (Fujian sand on turned steel): the case files' own,
/// the hand-calibrated models/interfaces/fujian_sand_rough.yaml, or a calibrated set in its place
/// (a calibrated set must pass these validations too).
struct RoughModel {
  const char* label;
  const char* file;  ///< relative to the source tree; "" = as the case files say
};

/// Thesis cases run on demand through the code `aspi validate` uses (run_cases, 2 threads) and
/// kept for the life of the test binary, so each case runs at most once per binary, and a test
/// run alone (ctest starts one process per test) runs only the cases it needs.
class Programme {
 public:
  explicit Programme(const RoughModel& rough) {
    if (*rough.file)
      rough_ = cases::read_interface_model(
          io::InputNode::load_file(fs::path(ASPI_SOURCE_DIR) / rough.file));
  }
  /// Runs those of `names` (case file stems) not run yet, together, in 2 threads.
  void need(const std::vector<std::string>& names) {
    std::vector<fs::path> files;
    for (const auto& name : names)
      if (outcomes_.find(name) == outcomes_.end()) files.push_back(kThesis / (name + ".yaml"));
    cases::CaseEdit edit;
    if (rough_)
      edit = [this](cases::CaseDefinition& d) {
        if (d.interface.surface == rough_->surface && d.interface.soil.name == rough_->soil.name)
          d.interface = *rough_;
      };
    for (auto& o : cases::run_cases(files, 2, edit))
      outcomes_.emplace(o.file.stem().string(), std::move(o));
  }
  const cases::BatchOutcome& outcome(const std::string& name) {
    need({name});
    return outcomes_.at(name);
  }
  const drivers::PulloutMetrics& metrics(const std::string& name) {
    const cases::BatchOutcome& o = outcome(name);
    if (!o.result || !o.result->metrics)
      throw std::runtime_error("case " + name + " did not run: " + o.message);
    return *o.result->metrics;
  }
  bool replaces() const { return rough_.has_value(); }
  /// How many of the cases run so far ran with the replacement model (by its name).
  std::size_t replaced() const {
    std::size_t n = 0;
    for (const auto& [name, o] : outcomes_)
      n += rough_ && o.result && o.result->prepared.definition.interface.name == rough_->name;
    return n;
  }

 private:
  std::optional<drivers::InterfaceDefinition> rough_;
  std::map<std::string, cases::BatchOutcome> outcomes_;
};

class ThesisProgramme : public ::testing::TestWithParam<RoughModel> {
 protected:
  static Programme& programme() {
    static std::map<std::string, Programme> programmes;
    const RoughModel& m = GetParam();
    return programmes.try_emplace(m.label, m).first->second;
  }
};

std::string label_of(const ::testing::TestParamInfo<RoughModel>& i) {
  return std::string(i.param.label);
}

INSTANTIATE_TEST_SUITE_P(
    , ThesisProgramme,
    ::testing::Values(RoughModel{"CaseFiles", ""},
                      // Calibrated by cases/calibration/fujian_sand_rough_programme.yaml on the DEM
                      // curve shapes, the lab angles and seven results of these cases (the
                      // Rough-17/34/50 peaks, Rough-34's peak displacement and u_c, R-34-A20's
                      // T_u/T_1, R-34-A2.5's T_p/T_1); the other checks below validate it.
                      RoughModel{"CalibratedProgramme",
                                 "models/interfaces/fujian_sand_rough_programme.yaml"}),
    label_of);

// Calibrated sets that fail some of these checks (dem_reference/results/calibration_studies/
// README.md gives their numbers, which come from here), kept out of the suite and run by hand:
//   build/release/tests/test_report_validate --gtest_also_run_disabled_tests \
//     --gtest_filter='DISABLED_Candidates/*'
// Each takes its monotonic constants from a DEM box alone (the lab-first 25.5 mm box, the full
// 60 mm one, and the full one with a quarter of the thesis's rolling stiffness) and two cyclic
// constants from R-34-A20 and R-34-A2.5.
INSTANTIATE_TEST_SUITE_P(
    DISABLED_Candidates, ThesisProgramme,
    ::testing::Values(RoughModel{"LabFirstBox",
                                 "dem_reference/results/calibration_studies/interfaces/"
                                 "fujian_sand_rough_labfirst_pullouts.yaml"},
                      RoughModel{"LabFirstFullBox",
                                 "dem_reference/results/calibration_studies/interfaces/"
                                 "fujian_sand_rough_labfirst_full_pullouts.yaml"},
                      RoughModel{"SoftRollFullBox",
                                 "dem_reference/results/calibration_studies/interfaces/"
                                 "fujian_sand_rough_softroll_full_pullouts.yaml"}),
    label_of);

std::vector<std::string> all_thesis_cases() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(kThesis))
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

double kN(double newton_per_m) { return newton_per_m / 1e3; }

TEST_P(ThesisProgramme, EveryCaseRuns) {
  const std::vector<std::string> names = all_thesis_cases();
  EXPECT_EQ(names.size(), 27u);
  programme().need(names);
  for (const auto& name : names) {
    const cases::BatchOutcome& o = programme().outcome(name);
    EXPECT_TRUE(o.result.has_value()) << name << ": " << o.message;
    if (o.result) std::printf("%-24s %6.2f s\n", name.c_str(), o.result->seconds);
  }
  // A replacement model must have replaced the rough pipe's model in its nine cases.
  if (programme().replaces()) EXPECT_EQ(programme().replaced(), 9u);
}

// Rough pipe peak at 17/34/50 kPa within 15 % of 5.63/9.49/14.02 kN/m, with softening.
TEST_P(ThesisProgramme, RoughPeaksWithin15PercentWithSoftening) {
  const std::map<int, double> measured = {{17, 5.63e3}, {34, 9.49e3}, {50, 14.02e3}};
  programme().need({"pullout_rough_17", "pullout_rough_34", "pullout_rough_50"});
  for (const auto& [kPa, T] : measured) {
    const auto& m = programme().metrics("pullout_rough_" + std::to_string(kPa));
    std::printf("Rough-%d: peak %.3f kN/m (measured %.2f, %+.1f %%), residual %.3f kN/m\n", kPa,
                kN(m.peak_resistance), kN(T), 100.0 * (m.peak_resistance / T - 1.0),
                kN(m.residual_resistance));
    EXPECT_LT(std::abs(m.peak_resistance - T) / T, 0.15) << "Rough-" << kPa;
    EXPECT_LT(m.residual_resistance, m.peak_resistance) << "Rough-" << kPa << " softens";
  }
}

// Rough/smooth peak ratio between 2.4 and 3.1 at each pressure.
TEST_P(ThesisProgramme, RoughToSmoothPeakRatio) {
  programme().need({"pullout_rough_17", "pullout_rough_34", "pullout_rough_50", "pullout_smooth_17",
                    "pullout_smooth_34", "pullout_smooth_50"});
  for (int kPa : {17, 34, 50}) {
    const double rough =
        programme().metrics("pullout_rough_" + std::to_string(kPa)).peak_resistance;
    const double smooth =
        programme().metrics("pullout_smooth_" + std::to_string(kPa)).peak_resistance;
    const double ratio = rough / smooth;
    std::printf("%d kPa: rough %.3f, smooth %.3f kN/m, ratio %.3f\n", kPa, kN(rough), kN(smooth),
                ratio);
    EXPECT_GE(ratio, 2.4) << kPa << " kPa";
    EXPECT_LE(ratio, 3.1) << kPa << " kPa";
  }
}

// Cyclic, 20 mm amplitude: T_u/T_1 = 0.62 +- 0.08 smooth and 0.32 +- 0.06 rough at every pressure.
TEST_P(ThesisProgramme, DegradationFactorsAt20mm) {
  programme().need({"cyclic_S-17-A20", "cyclic_S-34-A20", "cyclic_S-50-A20", "cyclic_R-17-A20",
                    "cyclic_R-34-A20", "cyclic_R-50-A20"});
  for (int kPa : {17, 34, 50}) {
    const auto& s = programme().metrics("cyclic_S-" + std::to_string(kPa) + "-A20");
    const auto& r = programme().metrics("cyclic_R-" + std::to_string(kPa) + "-A20");
    ASSERT_TRUE(s.degradation_factor && r.degradation_factor);
    std::printf("%d kPa: T_u/T_1 smooth %.3f (0.62 +- 0.08), rough %.3f (0.32 +- 0.06)\n", kPa,
                *s.degradation_factor, *r.degradation_factor);
    EXPECT_NEAR(*s.degradation_factor, 0.62, 0.08) << "S-" << kPa << "-A20";
    EXPECT_NEAR(*r.degradation_factor, 0.32, 0.06) << "R-" << kPa << "-A20";
  }
}

// "Most of it within two cycles", read as: more than half of the total drop T_1 - T_u has
// happened by the end of cycle 2, i.e. T_1 - T_2 > 0.5 (T_1 - T_u) with T_2 the loading peak of
// the second cycle and T_u that of the last.
TEST_P(ThesisProgramme, MostDegradationWithinTwoCycles) {
  programme().need({"cyclic_S-17-A20", "cyclic_S-34-A20", "cyclic_S-50-A20", "cyclic_R-17-A20",
                    "cyclic_R-34-A20", "cyclic_R-50-A20"});
  for (const char* pipe : {"S", "R"}) {
    for (int kPa : {17, 34, 50}) {
      const std::string name = std::string("cyclic_") + pipe + "-" + std::to_string(kPa) + "-A20";
      const auto& m = programme().metrics(name);
      ASSERT_GE(m.cycles.size(), 2u) << name;
      const double T1 = m.peak_resistance;
      const double T2 = m.cycles[1].loading_peak;
      const double Tu = m.cycles.back().loading_peak;
      const double share = (T1 - T2) / (T1 - Tu);
      std::printf("%s: T_1 %.3f, T_2 %.3f, T_u %.3f kN/m: %.0f %% of the drop by cycle 2\n",
                  name.c_str(), kN(T1), kN(T2), kN(Tu), 100.0 * share);
      EXPECT_GT(T1 - Tu, 0.0) << name << " degrades";
      EXPECT_GT(T1 - T2, 0.5 * (T1 - Tu)) << name;
    }
  }
}

// Changing the pressure from 17 to 50 kPa moves the factor by less than 15 %.
TEST_P(ThesisProgramme, DegradationFactorHardlyDependsOnPressure) {
  programme().need({"cyclic_S-17-A20", "cyclic_S-50-A20", "cyclic_R-17-A20", "cyclic_R-50-A20"});
  for (const char* pipe : {"S", "R"}) {
    const auto& low = programme().metrics(std::string("cyclic_") + pipe + "-17-A20");
    const auto& high = programme().metrics(std::string("cyclic_") + pipe + "-50-A20");
    ASSERT_TRUE(low.degradation_factor && high.degradation_factor);
    const double change =
        std::abs(*high.degradation_factor - *low.degradation_factor) / *low.degradation_factor;
    std::printf("%s: T_u/T_1 %.3f at 17 kPa, %.3f at 50 kPa: %.1f %% change\n", pipe,
                *low.degradation_factor, *high.degradation_factor, 100.0 * change);
    EXPECT_LT(change, 0.15) << pipe;
  }
}

// Post-cyclic, rough pipe: T_p/T_1 > 1.05 after 2.5 mm cycles, < 0.95 after 5 and 10 mm cycles.
TEST_P(ThesisProgramme, PostCyclicFactorsOfTheRoughPipe) {
  programme().need({"cyclic_R-34-A2.5", "cyclic_R-34-A5", "cyclic_R-34-A10"});
  const auto factor = [](const std::string& name) {
    const auto& m = programme().metrics(name);
    if (!m.post_cyclic_factor) throw std::runtime_error(name + " has no post-cyclic pull");
    std::printf("%s: T_1 %.3f kN/m, T_p/T_1 %.3f\n", name.c_str(), kN(m.peak_resistance),
                *m.post_cyclic_factor);
    return *m.post_cyclic_factor;
  };
  EXPECT_GT(factor("cyclic_R-34-A2.5"), 1.05);
  EXPECT_LT(factor("cyclic_R-34-A5"), 0.95);
  EXPECT_LT(factor("cyclic_R-34-A10"), 0.95);
}

// Unsaturated, 17 kPa: saturated peak within 15 % of 4.44 kN/m, s = 70.2 kPa within 15 % of
// 11.95 kN/m, peaks increasing with suction, and less settlement (magnitude) when unsaturated.
TEST_P(ThesisProgramme, UnsaturatedPeaksAndSettlement) {
  const std::vector<std::string> tests = {"unsat_P17Wsat", "unsat_P17W17", "unsat_P17W15",
                                          "unsat_P17W14"};
  programme().need(tests);
  for (const auto& name : tests) {
    const auto& m = programme().metrics(name);
    std::printf("%s: peak %.3f kN/m, final settlement %.3f mm\n", name.c_str(),
                kN(m.peak_resistance), m.final_settlement * 1e3);
  }
  const auto& sat = programme().metrics("unsat_P17Wsat");
  const auto& dry14 = programme().metrics("unsat_P17W14");
  EXPECT_LT(std::abs(sat.peak_resistance - 4.44e3) / 4.44e3, 0.15);
  EXPECT_LT(std::abs(dry14.peak_resistance - 11.95e3) / 11.95e3, 0.15);
  for (std::size_t i = 1; i < tests.size(); ++i)
    EXPECT_GT(programme().metrics(tests[i]).peak_resistance,
              programme().metrics(tests[i - 1]).peak_resistance)
        << tests[i] << " vs " << tests[i - 1];
  for (std::size_t i = 1; i < tests.size(); ++i)
    EXPECT_LT(std::abs(programme().metrics(tests[i]).final_settlement),
              std::abs(sat.final_settlement))
        << tests[i] << " settles less than the saturated test";
}

// aspi's RMSE of T/(pi D) is below ALA 2001's and the thesis closed form's on each set.
TEST_P(ThesisProgramme, AspiBeatsBothBaselinesOnEachSet) {
  std::vector<std::string> names;
  for (const auto& file : validation_case_files(kThesis)) names.push_back(file.stem().string());
  programme().need(names);
  std::vector<const cases::CaseResult*> results;
  for (const auto& name : names) {
    const cases::BatchOutcome& o = programme().outcome(name);
    ASSERT_TRUE(o.result.has_value()) << name << ": " << o.message;
    results.push_back(&*o.result);
  }
  const ValidationTable table = build_validation_table(results);
  std::printf("%s", validation_text(table).c_str());
  for (const auto& [name, set] :
       {std::pair<std::string, const ValidationSet*>{"dry", &table.dry},
        std::pair<std::string, const ValidationSet*>{"unsaturated", &table.unsaturated}}) {
    ASSERT_FALSE(set->tests.empty()) << name;
    EXPECT_LT(set->rmse_aspi, set->rmse_ala2001) << name;
    EXPECT_LT(set->rmse_aspi, set->rmse_thesis) << name;
  }
  EXPECT_EQ(table.dry.tests.size(), 3u);
  EXPECT_EQ(table.unsaturated.tests.size(), 2u);
}

// docs/validation.md is what `aspi validate --doc` writes from the code: the results of every
// thesis case (the ones this binary has run anyway) and the calibrated models against the stored
// DEM curves, formatted by the same function.
TEST_P(ThesisProgramme, ValidationDocumentIsCurrent) {
  if (programme().replaces()) GTEST_SKIP() << "the document shows the case files' models";
  const std::vector<std::string> names = all_thesis_cases();
  programme().need(names);
  std::vector<cases::BatchOutcome> outcomes;
  for (const auto& name : names) outcomes.push_back(programme().outcome(name));
  const fs::path root(ASPI_SOURCE_DIR);
  const std::string generated = validation_markdown(
      outcomes, dem_comparisons(root, root / "dem_reference" / "results" / "calibration"));
  const fs::path file = root / "docs" / "validation.md";
  std::ifstream in(file, std::ios::binary);
  const std::string committed((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
  EXPECT_TRUE(generated == committed)
      << file.string() << " differs from what the code computes; regenerate it with\n  "
      << ASPI_BINARY_DIR << "/aspi validate --doc " << file.string();
  if (generated != committed) {
    const fs::path fresh = fs::path(ASPI_BINARY_DIR) / "validation.generated.md";
    std::ofstream(fresh, std::ios::binary) << generated;
    std::printf("generated document written to %s\n", fresh.string().c_str());
  }
}

}  // namespace
}  // namespace aspi::report
