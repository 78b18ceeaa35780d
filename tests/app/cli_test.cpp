// Unit tests of the `aspi` command line (app/cli.hpp) run in-process: exit codes and outputs.
#include "app/cli.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli_fixture.hpp"
#include "core/logger.hpp"
#include "report/input_reference.hpp"

namespace aspi::app {
namespace {

namespace fs = std::filesystem;

const std::string kSource = ASPI_SOURCE_DIR;
const std::string kRough = kSource + "/models/interfaces/fujian_sand_rough.yaml";

class Cli : public CliFixture {
 protected:
  Cli() : CliFixture("aspi_cli_test_") {}

  /// What `aspi COMMAND... --help` prints (CLI11 writes help to std::cout), and its exit code.
  std::string help_of(const std::vector<std::string>& command, int& code) {
    std::ostringstream out;
    std::streambuf* old = std::cout.rdbuf(out.rdbuf());
    std::vector<std::string> args = command;
    args.push_back("--help");
    code = aspi_args(args);
    std::cout.rdbuf(old);
    return out.str();
  }
  std::string help_of(const std::vector<std::string>& command) {
    int code = -1;
    return help_of(command, code);
  }
};

/// A small valid pull-out case (2 mm at 0.02 mm steps); `protocol` and `extra` can replace parts.
std::string pullout_case(const std::string& protocol = "{type: monotonic, displacement: 2 mm}",
                         const std::string& pipe_extra = "") {
  return "kind: pullout\n"
         "title: short rough pull-out\n"
         "interface: " +
         kRough +
         "\n"
         "pipe: {diameter: 102 mm, wall_thickness: 4 mm, density: 7930 kg/m^3" +
         pipe_extra +
         "}\n"
         "box: {nominal_pressure: 34 kPa}\n"
         "protocol: " +
         protocol +
         "\n"
         "step: 0.02 mm\n"
         "measured: {peak_resistance: 9.49 kN/m, critical_displacement: 2.85 mm}\n";
}

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

std::string first_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

std::size_t line_count(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

bool empty_or_absent(const fs::path& dir) { return !fs::exists(dir) || fs::is_empty(dir); }

TEST_F(Cli, HelpAndVersionExitZero) {
  EXPECT_EQ(aspi({"--help"}), 0);
  EXPECT_EQ(aspi({"--version"}), 0);
  EXPECT_EQ(aspi({"run", "--help"}), 0);
  EXPECT_EQ(aspi({"validate", "--help"}), 0);
}

TEST_F(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(aspi({}), 2);
  EXPECT_EQ(aspi({"frobnicate"}), 2);
  EXPECT_EQ(aspi({"run", (dir_ / "case.yaml").string()}), 2);  // no --out
  EXPECT_EQ(aspi({"run", "--quiet", "--verbose", "x.yaml", "--out", "y"}), 2);
}

TEST_F(Cli, BadInputExitsTwoWithOneLocatedLineAndWritesNothing) {
  struct Bad {
    std::string name, text, location, key;
  };
  std::string saturation = pullout_case();
  saturation.replace(saturation.find("measured: {"), 11, "measured: {degree_of_saturation: 1.2, ");
  const std::vector<Bad> bad = {
      {"malformed.yaml", "kind: pullout\ntitle: [unclosed\n", "malformed.yaml:", ""},
      {"unknown_key.yaml", pullout_case() + "sucton: 0 kPa\n",
       "unknown_key.yaml:9:1:", "key 'sucton'"},
      {"bare_number.yaml", pullout_case("{type: monotonic, displacement: 2}"),
       "bare_number.yaml:6:", "key 'protocol.displacement'"},
      {"saturation.yaml", saturation, "saturation.yaml:8:", "key 'measured.degree_of_saturation'"},
      {"cycles.yaml", pullout_case("{type: cyclic, amplitude: 20 mm, cycles: 40}"),
       "cycles.yaml:6:", "key 'protocol.cycles'"},
  };
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.name);
    const fs::path file = write(b.name, b.text);
    const fs::path out = dir_ / ("out_" + b.name);
    log_.str("");
    EXPECT_EQ(aspi({"run", file.string(), "--out", out.string()}), 2);
    const std::string message = log();
    EXPECT_NE(message.find(b.location), std::string::npos) << message;
    if (!b.key.empty()) EXPECT_NE(message.find(b.key), std::string::npos) << message;
    EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
    EXPECT_FALSE(fs::exists(out)) << "nothing may be written on bad input";
  }
}

TEST_F(Cli, BadInputLeavesAnExistingOutputFolderEmpty) {
  const fs::path file = write("bad.yaml", pullout_case("{type: monotonic, displacement: -2 mm}"));
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  EXPECT_EQ(aspi({"run", file.string(), "--out", out.string()}), 2);
  EXPECT_TRUE(fs::is_empty(out)) << "not even a .tmp file";
}

TEST_F(Cli, MissingCaseFileExitsTwo) {
  EXPECT_EQ(aspi({"run", (dir_ / "absent.yaml").string(), "--out", (dir_ / "out").string()}), 2);
  EXPECT_NE(log().find("absent.yaml"), std::string::npos) << log();
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(Cli, OutputThatIsAFileExitsTwo) {
  const fs::path file = write("case.yaml", pullout_case());
  const fs::path out = write("not_a_folder", "x");
  EXPECT_EQ(aspi({"run", file.string(), "--out", out.string()}), 2);
  EXPECT_NE(log().find("not a directory"), std::string::npos) << log();
}

TEST_F(Cli, ComputationFailureExitsOne) {
  // Valid input, but contents far heavier than the soil below the pipe can bear: the pipe would
  // plunge, so the pull-out cannot be computed.
  const fs::path file = write("plunge.yaml", pullout_case("{type: monotonic, displacement: 2 mm}",
                                                          ", contents_weight: 1e4 kN/m"));
  const fs::path out = dir_ / "out";
  EXPECT_EQ(aspi({"run", file.string(), "--out", out.string()}), 1);
  const std::string message = log();
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 2) << message;  // running + error
  EXPECT_NE(message.find("error: "), std::string::npos) << message;
  EXPECT_TRUE(empty_or_absent(out));
}

TEST_F(Cli, RunWritesSummaryAndHistory) {
  const fs::path file = write("short.yaml", pullout_case());
  const fs::path out = dir_ / "out";
  ASSERT_EQ(aspi({"run", file.string(), "--out", out.string(), "--quiet"}), 0) << log();
  EXPECT_EQ(log(), "");
  const nlohmann::json s = read_json(out / "summary.json");
  for (const char* key :
       {"case", "title", "kind", "interface_model", "peak_resistance_kN_per_m",
        "critical_displacement_mm", "residual_resistance_kN_per_m", "final_settlement_mm",
        "initial_mean_contact_pressure_kPa", "k_cns_kPa_per_mm"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_EQ(s["case"], "short");
  EXPECT_EQ(s["kind"], "pullout");
  EXPECT_GT(s["peak_resistance_kN_per_m"].get<double>(), 0.0);
  EXPECT_NEAR(s["initial_mean_contact_pressure_kPa"].get<double>(), 23.2, 1.0);  // (1+K0)/2 34
  EXPECT_FALSE(s.contains("cycles"));
  EXPECT_FALSE(s.contains("degradation_factor"));
  EXPECT_EQ(first_line(out / "history.csv"),
            "step,displacement_mm,force_kN_per_m,mean_contact_pressure_kPa,crown_pressure_kPa,"
            "shoulder_pressure_kPa,springline_pressure_kPa,haunch_pressure_kPa,"
            "invert_pressure_kPa,mean_shear_stress_kPa,settlement_mm");
  EXPECT_EQ(line_count(out / "history.csv"), 1u + 101u);  // header, u = 0 and 100 steps
  for (const auto& entry : fs::directory_iterator(out))
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
}

TEST_F(Cli, CyclicRunReportsCyclesAndFactors) {
  const fs::path file = write(
      "cyclic.yaml",
      pullout_case("{type: cyclic, amplitude: 1 mm, cycles: 2, post_cyclic_displacement: 1 mm}"));
  const fs::path out = dir_ / "out";
  ASSERT_EQ(aspi({"run", file.string(), "--out", out.string(), "--quiet"}), 0) << log();
  const nlohmann::json s = read_json(out / "summary.json");
  ASSERT_TRUE(s.contains("cycles"));
  ASSERT_EQ(s["cycles"].size(), 2u);
  EXPECT_EQ(s["cycles"][0]["cycle"], 1);
  EXPECT_GT(s["cycles"][0]["loading_peak_kN_per_m"].get<double>(), 0.0);
  EXPECT_GT(s["cycles"][1]["unloading_peak_kN_per_m"].get<double>(), 0.0);
  EXPECT_TRUE(s.contains("degradation_factor"));
  EXPECT_TRUE(s.contains("post_cyclic_factor"));
}

TEST_F(Cli, DirectShearRunWritesItsOutputs) {
  const fs::path file = write("shear.yaml",
                              "kind: direct_shear\n"
                              "title: CNS direct shear, rough interface\n"
                              "interface: " +
                                  kRough +
                                  "\n"
                                  "normal: {type: cns, stress: 34 kPa, stiffness: 30 kPa/mm}\n"
                                  "protocol: {type: monotonic, displacement: 3 mm}\n"
                                  "step: 0.01 mm\n");
  const fs::path out = dir_ / "out";
  ASSERT_EQ(aspi({"run", file.string(), "--out", out.string(), "--quiet"}), 0) << log();
  const nlohmann::json s = read_json(out / "summary.json");
  for (const char* key : {"peak_stress_ratio", "peak_friction_angle_deg", "final_stress_ratio",
                          "final_friction_angle_deg", "max_dilation_mm", "k_cns_kPa_per_mm"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_EQ(s["kind"], "direct_shear");
  EXPECT_EQ(first_line(out / "history.csv"),
            "step,displacement_mm,shear_stress_kPa,normal_stress_kPa,normal_displacement_mm,"
            "void_ratio");
  EXPECT_EQ(line_count(out / "history.csv"), 1u + 301u);
}

TEST_F(Cli, ValidateWritesTheTableAsJson) {
  const fs::path cases = dir_ / "cases";
  fs::create_directories(cases);
  std::ofstream(cases / "pullout_short.yaml") << pullout_case() << "# rough\n";
  std::ofstream(cases / "no_peak.yaml") << "kind: pullout\n";  // skipped: no measured peak
  std::string with_coating =
      pullout_case("{type: monotonic, displacement: 2 mm}", ", ala_coating: rough_steel");
  std::ofstream(cases / "pullout_coated.yaml") << with_coating;
  // pullout_short.yaml has no ala_coating: the ALA baseline cannot be formed (bad input).
  EXPECT_EQ(aspi({"validate", "--cases", cases.string(), "--quiet"}), 2);
  fs::remove(cases / "pullout_short.yaml");
  const fs::path json = dir_ / "validation.json";
  ASSERT_EQ(aspi({"validate", "--cases", cases.string(), "--json", json.string(), "--quiet"}), 0)
      << log();
  const nlohmann::json v = read_json(json);
  const auto& dry = v["sets"]["dry"];
  ASSERT_EQ(dry["tests"].size(), 1u);
  EXPECT_EQ(dry["tests"][0]["name"], "pullout_coated");
  EXPECT_DOUBLE_EQ(dry["tests"][0]["measured_kN_per_m"].get<double>(), 9.49);
  for (const char* key : {"aspi_kN_per_m", "ala2001_kN_per_m", "thesis_kN_per_m"})
    EXPECT_TRUE(dry["tests"][0].contains(key)) << key;
  for (const char* key : {"aspi", "ala2001", "thesis"})
    EXPECT_TRUE(dry["rmse_kPa"].contains(key)) << key;
  EXPECT_TRUE(v["sets"]["unsaturated"]["tests"].empty());
  EXPECT_EQ(aspi({"validate", "--cases", (dir_ / "absent").string()}), 2);
}

TEST_F(Cli, EveryCommandsHelpHasAnExample) {
  const std::vector<std::vector<std::string>> commands = {
      {"run"}, {"report"}, {"validate"}, {"calibrate"}, {"bench"}, {"bench", "pipeline"}, {"keys"}};
  for (const auto& command : commands) {
    std::string name;
    for (const auto& w : command) name += (name.empty() ? "" : " ") + w;
    int code = -1;
    const std::string help = help_of(command, code);
    EXPECT_EQ(code, 0) << name;
    EXPECT_NE(help.find("Example"), std::string::npos) << name << ":\n" << help;
    EXPECT_NE(help.find("  aspi " + name), std::string::npos) << name << ":\n" << help;
  }
}

TEST_F(Cli, SameMeaningSameFlagOnEveryCommand) {
  // Each shared meaning has one long name and one short name wherever it appears.
  const std::vector<std::pair<std::string, std::string>> shared = {{"--out", "-o,--out"},
                                                                   {"--quiet", "-q,--quiet"},
                                                                   {"--verbose", "-v,--verbose"},
                                                                   {"--threads", "-j,--threads"}};
  const std::vector<std::vector<std::string>> commands = {
      {"run"}, {"report"}, {"validate"}, {"calibrate"}, {"bench", "pipeline"}, {"keys"}};
  for (const auto& command : commands) {
    const std::string help = help_of(command);
    ASSERT_FALSE(help.empty()) << command[0];
    for (const auto& [flag, spelled] : shared) {
      const bool has = help.find(flag + " ") != std::string::npos ||
                       help.find(flag + ",") != std::string::npos ||
                       help.find(flag + "\n") != std::string::npos;
      if (has)
        EXPECT_NE(help.find(spelled), std::string::npos)
            << command[0] << ": " << flag << " is not spelled " << spelled << "\n"
            << help;
    }
  }
  // Parallel work and reports use the same flags as run and validate.
  EXPECT_NE(help_of({"validate"}).find("-j,--threads"), std::string::npos);
  const std::string calibrate = help_of({"calibrate"});
  for (const char* flag : {"-j,--threads", "--report", "-q,--quiet", "-v,--verbose", "-o,--out"})
    EXPECT_NE(calibrate.find(flag), std::string::npos) << flag << "\n" << calibrate;
  // No pretend --resume where nothing resumes: calibrate reuses stored DEM runs by itself.
  // (An option is listed on its own line: "  --resume ..."; the footer may name it.)
  EXPECT_EQ(calibrate.find("\n  --resume"), std::string::npos) << calibrate;
  EXPECT_NE(help_of({"run"}).find("\n  --resume"), std::string::npos);
}

TEST_F(Cli, CalibrateTakesThreadsAndTheOldJobsSpelling) {
  // A spec that does not exist is bad input reported by the command (in the log), after the
  // options were parsed; an unknown option would be CLI11's usage error with an empty log.
  const std::string spec = (dir_ / "absent_spec.yaml").string();
  for (const char* flag : {"--threads", "-j", "--jobs"}) {
    log_.str("");
    EXPECT_EQ(aspi({"calibrate", spec, "--out", (dir_ / "cal").string(), flag, "2"}), 2) << flag;
    EXPECT_NE(log().find("absent_spec.yaml"), std::string::npos) << flag << ": " << log();
  }
  log_.str("");
  EXPECT_EQ(aspi({"calibrate", spec, "--out", (dir_ / "cal").string(), "--nonsense"}), 2);
  EXPECT_EQ(log().find("absent_spec.yaml"), std::string::npos) << log();
  EXPECT_EQ(aspi({"calibrate", spec, "--out", "x", "--quiet", "--verbose"}), 2);
}

// A calibration at suction reports every test's suction and the retention curve fitted to the
// DEM's degree of saturation, in calibration.md and calibration.json (stored DEM curves only).
// --model-out keeps the spec's model_out (models/) untouched.
TEST_F(Cli, CalibrationAtSuctionReportsTheRetentionFit) {
  const fs::path out = dir_ / "cal";
  const fs::path model = dir_ / "pendular.yaml";
  const fs::path committed =
      ASPI_SOURCE_DIR "/models/interfaces/fujian_sand_rough_dem_pendular.yaml";
  const auto committed_time = fs::last_write_time(committed);
  ASSERT_EQ(aspi({"calibrate", ASPI_SOURCE_DIR "/cases/calibration/dem_rough_pendular.yaml",
                  "--out", out.string(), "--model-out", model.string(), "--no-run", "-q"}),
            0)
      << log();
  EXPECT_TRUE(fs::exists(model));
  EXPECT_EQ(fs::last_write_time(committed), committed_time) << "the committed model was written";
  std::ifstream md_in(out / "calibration.md");
  const std::string md((std::istreambuf_iterator<char>(md_in)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("## Retention curve (fit.retention: dem)"), std::string::npos);
  EXPECT_NE(md.find("| suction kPa |"), std::string::npos);
  const nlohmann::json j = read_json(out / "calibration.json");
  ASSERT_EQ(j["retention"]["points"].size(), 5u);  // 50 to 1000 kPa
  for (const auto& p : j["retention"]["points"])
    EXPECT_NEAR(p["model_S_r"].get<double>() / p["dem_S_r"].get<double>(), 1.0, 0.25);
  double largest = 0.0;
  for (const auto& t : j["tests"]) largest = std::max(largest, t["suction_kPa"].get<double>());
  EXPECT_DOUBLE_EQ(largest, 1000.0);
}

TEST_F(Cli, KeysRewritesTheReadmeBlockAndRejectsUnknownKinds) {
  const fs::path readme = write("README.md", std::string("# title\n\n") + report::kReferenceBegin +
                                                 "\nstale\n" + report::kReferenceEnd + "\nafter\n");
  ASSERT_EQ(aspi({"keys", "--readme", readme.string(), "--quiet"}), 0) << log();
  std::ifstream in(readme);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), std::string("# title\n\n") + report::kReferenceBegin + "\n" +
                            report::input_reference_markdown() + report::kReferenceEnd +
                            "\nafter\n");
  EXPECT_EQ(aspi({"keys", "--readme", write("plain.md", "no markers\n").string()}), 2);
  EXPECT_NE(log().find("no lines"), std::string::npos) << log();
  EXPECT_EQ(aspi({"keys", "pipe"}), 2);
  EXPECT_NE(log().find("known: case, soil, interface, pipeline, calibration"), std::string::npos)
      << log();
  EXPECT_EQ(aspi({"keys", "pipeline", "--readme", readme.string()}), 2);  // one or the other
}

}  // namespace
}  // namespace aspi::app
