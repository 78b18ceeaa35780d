// `aspi uq`: the block-PGD study against O'Rourke-Nordberg by quadrature, ranks, resumption, bad
// input.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "process/summary_compare.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kAspi = ASPI_BINARY_DIR "/aspi";
// As root OpenMPI needs its two consent variables; --oversubscribe keeps 2 ranks on any cores.
const std::string kMpirun =
    "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " ASPI_MPIEXEC
    " -n 2 --oversubscribe ";

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh_dir(const std::string& tag) {
  const fs::path dir =
      fs::temp_directory_path() / ("aspi_uq_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// samples.csv as rows of column -> text.
std::vector<std::map<std::string, std::string>> read_csv(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream h(line);
  for (std::string c; std::getline(h, c, ',');) header.push_back(c);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::stringstream r(line);
    std::map<std::string, std::string> row;
    std::size_t k = 0;
    for (std::string c; std::getline(r, c, ',') && k < header.size(); ++k) row[header[k]] = c;
    rows.push_back(row);
  }
  return rows;
}

double phi_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

// The study's inputs (cases/uq/block_pgd_verification.yaml and its case), restated here.
constexpr double kD = 0.3239, kT = 0.0095, kE = 207e9;   // pipe (m, m, Pa)
constexpr double kGamma = 18e3, kK0 = 0.5, kPhi = 36.0;  // N/m^3, -, deg
constexpr double kCoating = 0.6;                         // ALA 2001 f, fusion-bonded epoxy
constexpr double kBlock = 300.0;                         // L (m)
constexpr double kCoverMean = 1.2, kCoverSd = 0.3;       // lognormal (m)
constexpr double kMoveMean = 0.08, kMoveSd = 0.03;       // normal (m)

double EA() { return kE * M_PI * (kD - kT) * kT; }
/// ALA 2001 axial capacity T_u = pi D H gamma (1 + K0)/2 tan(f phi) (N/m).
double t_u(double H) {
  return M_PI * kD * H * kGamma * (1 + kK0) / 2 * std::tan(kCoating * kPhi * M_PI / 180);
}
/// O'Rourke & Nordberg (1992) block PGD: eps = (t_u/EA) min(sqrt(|delta| EA/t_u), L/2).
double block_strain(double H, double delta) {
  const double t = t_u(H);
  return t / EA() * std::min(std::sqrt(std::abs(delta) * EA() / t), kBlock / 2);
}
/// P(eps > e) by Simpson's rule over the cover's normal score z: H = exp(mu + s z) (lognormal of
/// mean kCoverMean, sd kCoverSd); given H, eps > e iff t_u L/(2EA) > e and |delta| > e^2 EA/t_u.
double exceedance_by_quadrature(double e) {
  const double s2 = std::log1p((kCoverSd / kCoverMean) * (kCoverSd / kCoverMean));
  const double mu = std::log(kCoverMean) - 0.5 * s2, s = std::sqrt(s2);
  const int n = 20000;
  const double a = -9.0, b = 9.0, h = (b - a) / n;
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double z = a + k * h;
    const double t = t_u(std::exp(mu + s * z));
    if (t * kBlock / (2 * EA()) <= e) continue;
    const double d = e * e * EA() / t;
    const double p = 1 - phi_cdf((d - kMoveMean) / kMoveSd) + phi_cdf((-d - kMoveMean) / kMoveSd);
    const double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
    sum += w * std::exp(-0.5 * z * z) / std::sqrt(2 * M_PI) * p;
  }
  return sum * h / 3;
}

TEST(UqStudy, BlockPgdExceedanceMatchesOrourkeNordbergQuadrature) {
  const fs::path dir = fresh_dir("block_pgd");
  ASSERT_EQ(
      run(kMpirun + kAspi + " uq " ASPI_SOURCE_DIR "/cases/uq/block_pgd_verification.yaml --out " +
          (dir / "out").string() + " -q"),
      0);
  const nlohmann::json s = nlohmann::json::parse(read_text(dir / "out" / "summary.json"));
  EXPECT_EQ(s["failed"].get<int>(), 0);
  // Per sample: the pipeline strain against the closed form, within 2 %. The 2 m elements
  // resolve the movement-controlled strain from below (-1.0 % at |delta| = 40 mm, -1.6 % at
  // 20 mm, -2.3 % at 10 mm: the element strain lies about 0.6 h t_u/EA under the peak at the
  // block's edge; the slip length shrinks with the movement, so below 20 mm it is not compared);
  // where the block length governs the two agree but near the crossing of the two branches.
  int movement_controlled = 0, length_controlled = 0;
  for (const auto& row : read_csv(dir / "out" / "samples.csv")) {
    const double H = std::stod(row.at("cover_m")), delta = std::stod(row.at("movement_m"));
    const double eps = std::stod(row.at("max_tensile_strain"));
    const bool by_movement = std::sqrt(std::abs(delta) * EA() / t_u(H)) < kBlock / 2;
    (by_movement ? movement_controlled : length_controlled)++;
    if (std::abs(delta) > 0.02)
      EXPECT_NEAR(eps / block_strain(H, delta), 1.0, 0.02) << "H " << H << " delta " << delta;
  }
  EXPECT_EQ(movement_controlled + length_controlled, 2000);
  EXPECT_GT(movement_controlled, 200);  // both branches of the closed form are exercised
  EXPECT_GT(length_controlled, 200);
  // The probability of exceedance: the quadrature's inside aspi's 95 % Monte Carlo interval at
  // 2,000 samples. The mesh's strain deficit in the movement branch moves the probability by
  // -0.007 at 5e-4 and -0.004 at 6e-4 (the quadrature with that deficit), a third of the
  // intervals' half-widths (0.021, 0.013).
  int checked = 0;
  for (const auto& e : s["exceedance"]) {
    if (e["quantity"] == "max_utilisation") continue;
    const double limit = e["limit"].get<double>();
    const double p = exceedance_by_quadrature(limit);
    EXPECT_GE(p, e["wilson_low"].get<double>()) << e.dump();
    EXPECT_LE(p, e["wilson_high"].get<double>()) << e.dump();
    ++checked;
    std::printf("P(%s > %g): aspi %.4f [%.4f, %.4f], quadrature %.4f\n",
                e["quantity"].get<std::string>().c_str(), limit, e["probability"].get<double>(),
                e["wilson_low"].get<double>(), e["wilson_high"].get<double>(), p);
  }
  EXPECT_EQ(checked, 3);
  fs::remove_all(dir);
}

/// Saltelli (2010, centred outputs) and Jansen (1999) estimators, restated for the comparison.
std::pair<double, double> first_and_total(const std::vector<double>& fA,
                                          const std::vector<double>& fB,
                                          const std::vector<double>& fAB) {
  const double n = double(fA.size());
  double m = 0;
  for (std::size_t r = 0; r < fA.size(); ++r) m += (fA[r] + fB[r]) / (2 * n);
  double V = 0, s = 0, t = 0;
  for (std::size_t r = 0; r < fA.size(); ++r) {
    V += ((fA[r] - m) * (fA[r] - m) + (fB[r] - m) * (fB[r] - m)) / (2 * n - 1);
    s += (fB[r] - m) * (fAB[r] - fA[r]) / n;
    t += (fA[r] - fAB[r]) * (fA[r] - fAB[r]) / (2 * n);
  }
  return {s / V, t / V};
}

TEST(UqStudy, SobolIndicesOfTheBlockPgdMatchTheClosedFormOnTheSameDesign) {
  // The pick-freeze design of 128 base rows (512 runs) on the case's 2 m elements: the indices of
  // aspi's governing strain against those of the closed form evaluated at the same drawn inputs.
  // They differ by the strain's mesh error alone (about 1 % at 2 m, which moves the indices by
  // about 0.02); the estimators themselves are verified on Ishigami (tests/uq).
  const fs::path dir = fresh_dir("sobol");
  std::string c = read_text(ASPI_SOURCE_DIR "/cases/uq/block_pgd_case.yaml");
  std::ofstream(dir / "case.yaml") << c;
  std::ofstream(dir / "study.yaml")
      << "kind: uq_study\ncase: case.yaml\n"
         "sampling: {method: monte_carlo, samples: 128, seed: 3}\n"
         "inputs:\n"
         "  - {name: cover, target: 'soil_zones[0].cover', unit: m, distribution: lognormal,\n"
         "     mean: 1.2 m, sd: 0.3 m}\n"
         "  - {name: movement, target: loads.ground_movement.displacement, unit: m,\n"
         "     distribution: normal, mean: 0.08 m, sd: 0.03 m}\n"
         "sensitivity: {resamples: 200}\n";
  ASSERT_EQ(run(kMpirun + kAspi + " uq " + (dir / "study.yaml").string() + " --out " +
                (dir / "out").string() + " -q"),
            0);
  const auto rows = read_csv(dir / "out" / "samples.csv");
  ASSERT_EQ(rows.size(), 128u * 4u);
  std::vector<double> fA, fB, fAB[2];
  for (std::size_t r = 0; r < 128; ++r)
    for (std::size_t v = 0; v < 4; ++v) {
      const auto& row = rows[r * 4 + v];
      ASSERT_EQ(std::stoul(row.at("base_row")), r);
      ASSERT_EQ(std::stoul(row.at("variant")), v);
      const double f = block_strain(std::stod(row.at("cover_m")), std::stod(row.at("movement_m")));
      (v == 0 ? fA : v == 1 ? fB : fAB[v - 2]).push_back(f);
    }
  // The design: variant 2 is A with the cover from B, variant 3 A with the movement from B.
  EXPECT_EQ(rows[2].at("cover_m"), rows[1].at("cover_m"));
  EXPECT_EQ(rows[2].at("movement_m"), rows[0].at("movement_m"));
  EXPECT_EQ(rows[3].at("movement_m"), rows[1].at("movement_m"));
  const nlohmann::json s = nlohmann::json::parse(read_text(dir / "out" / "summary.json"));
  const auto& indices = s["sensitivity"]["indices"];
  ASSERT_EQ(indices.size(), 2u);
  for (std::size_t g = 0; g < 2; ++g) {
    const auto [first, total] = first_and_total(fA, fB, fAB[g]);
    EXPECT_NEAR(indices[g]["first"].get<double>(), first, 0.05) << indices[g].dump();
    EXPECT_NEAR(indices[g]["total"].get<double>(), total, 0.05) << indices[g].dump();
    EXPECT_LE(indices[g]["first_low"].get<double>(), indices[g]["first"].get<double>());
    EXPECT_GE(indices[g]["total_high"].get<double>(), indices[g]["total"].get<double>());
    std::printf("%s: first %.3f (closed form %.3f), total %.3f (%.3f)\n",
                indices[g]["group"].get<std::string>().c_str(), indices[g]["first"].get<double>(),
                first, indices[g]["total"].get<double>(), total);
  }
  fs::remove_all(dir);
}

/// A small Latin-hypercube study of the block case on coarse elements (seconds).
fs::path write_small_study(const fs::path& dir, const std::string& correlation = "0.3") {
  std::string c = read_text(ASPI_SOURCE_DIR "/cases/uq/block_pgd_case.yaml");
  const std::string mesh = "element_size: 2 m";
  c.replace(c.find(mesh), mesh.size(), "element_size: 10 m");
  std::ofstream(dir / "case.yaml") << c;
  std::ofstream(dir / "study.yaml")
      << "kind: uq_study\ncase: case.yaml\n"
         "sampling: {method: latin_hypercube, samples: 9, seed: 3}\n"
         "inputs:\n"
         "  - {name: cover, target: 'soil_zones[0].cover', unit: m,\n"
         "     distribution: lognormal, mean: 1.2 m, sd: 0.2 m}\n"
         "  - {name: movement, target: loads.ground_movement.displacement,\n"
         "     unit: m, distribution: uniform, lower: 0.02 m, upper: 0.2 m}\n"
         "correlations:\n"
         "  - {between: [cover, movement], value: " +
             correlation +
             "}\n"
             "limits: {tensile_strain: [0.0005]}\n";
  return dir / "study.yaml";
}

TEST(UqStudy, OneRankTwoRanksAndAGroupOfTwoGiveTheSameSamplesAndAStoppedStudyContinues) {
  const fs::path dir = fresh_dir("ranks");
  const fs::path study = write_small_study(dir);
  ASSERT_EQ(run(kAspi + " uq " + study.string() + " --out " + (dir / "one").string() + " -q"), 0);
  ASSERT_EQ(
      run(kMpirun + kAspi + " uq " + study.string() + " --out " + (dir / "two").string() + " -q"),
      0);
  const std::string csv = read_text(dir / "one" / "samples.csv");
  EXPECT_EQ(read_csv(dir / "one" / "samples.csv").size(), 9u);
  EXPECT_EQ(csv, read_text(dir / "two" / "samples.csv"));
  EXPECT_EQ(read_text(dir / "one" / "summary.json"), read_text(dir / "two" / "summary.json"));
  // One group of two ranks solving each sample together (a PETSc sub-communicator): the same
  // inputs exactly, the same results to round-off of the parallel assembly.
  ASSERT_EQ(run(kMpirun + kAspi + " uq " + study.string() + " --out " + (dir / "group").string() +
                " --ranks-per-sample 2 -q"),
            0);
  const auto one_rows = read_csv(dir / "one" / "samples.csv");
  const auto group_rows = read_csv(dir / "group" / "samples.csv");
  ASSERT_EQ(group_rows.size(), one_rows.size());
  for (std::size_t r = 0; r < one_rows.size(); ++r)
    for (const auto& [column, text] : one_rows[r]) {
      if (column.rfind("max_", 0) != 0) {
        EXPECT_EQ(group_rows[r].at(column), text) << "row " << r << " " << column;
        continue;
      }
      const double a = std::stod(text), b = std::stod(group_rows[r].at(column));
      EXPECT_LE(std::abs(a - b), 1e-8 * std::abs(a) + 1e-300) << "row " << r << " " << column;
    }
  int compared = 0;
  aspi::test::expect_same_summary(nlohmann::json::parse(read_text(dir / "one" / "summary.json")),
                                  nlohmann::json::parse(read_text(dir / "group" / "summary.json")),
                                  "summary", compared);
  EXPECT_GT(compared, 30);
  // A group size that does not divide the ranks is bad input: exit 2, nothing written.
  EXPECT_EQ(run(kAspi + " uq " + study.string() + " --out " + (dir / "bad").string() +
                " --ranks-per-sample 2 -q 2>/dev/null"),
            2);
  EXPECT_FALSE(fs::exists(dir / "bad"));
  // Stop: samples 2 and 7 and the documents are gone, as if the study had been killed.
  for (const char* f :
       {"samples/sample_000002.json", "samples/sample_000007.json", "samples.csv", "summary.json"})
    fs::remove(dir / "two" / f);
  const std::string kept = read_text(dir / "two" / "samples/sample_000004.json");
  ASSERT_EQ(run(kAspi + " uq " + study.string() + " --out " + (dir / "two").string() + " -q"), 0);
  EXPECT_EQ(csv, read_text(dir / "two" / "samples.csv"));
  EXPECT_EQ(kept, read_text(dir / "two" / "samples/sample_000004.json"));  // not run again
  // --samples changes the study: the stored samples are refused, exit 2.
  EXPECT_EQ(run(kAspi + " uq " + study.string() + " --out " + (dir / "two").string() +
                " --samples 5 -q 2>/dev/null"),
            2);
  fs::remove_all(dir);
}

TEST(UqStudy, BadStudyExitsTwoAndWritesNothing) {
  const fs::path dir = fresh_dir("bad");
  const fs::path study = write_small_study(dir, "1.5");
  EXPECT_EQ(
      run(kAspi + " uq " + study.string() + " --out " + (dir / "out").string() + " -q 2>/dev/null"),
      2);
  EXPECT_FALSE(fs::exists(dir / "out"));
  std::string text = read_text(study);
  text.replace(text.find("value: 1.5"), 10, "value: 0.3");
  text.replace(text.find("soil_zones[0].cover"), 19, "soil_zones[0].covers");
  std::ofstream(dir / "typo.yaml") << text;
  const std::string err = (dir / "err.txt").string();
  EXPECT_EQ(run(kAspi + " uq " + (dir / "typo.yaml").string() + " --out " + (dir / "out").string() +
                " -q 2>" + err),
            2);
  EXPECT_NE(read_text(err).find("is not a value of the case"), std::string::npos) << read_text(err);
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

}  // namespace
