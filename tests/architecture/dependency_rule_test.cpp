// Checks docs/design.md's dependency rule: every #include in src/ and dem_reference/ stays within
// the modules (and third-party libraries) its folder may use.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <string>

namespace {

namespace fs = std::filesystem;

// docs/design.md, "Dependency rule": module -> modules it may include (itself always allowed).
const std::map<std::string, std::set<std::string>> kAllowedModules = {
    {"core", {}},
    {"io", {"core"}},
    {"soil", {"core"}},
    {"interface", {"core", "soil"}},
    {"guidelines", {"core", "soil"}},
    {"drivers", {"core", "io", "soil", "interface", "guidelines"}},
    {"pipeline", {"core", "io", "soil", "interface", "guidelines"}},
    {"pipeline/results", {"core", "io", "soil", "interface", "guidelines", "pipeline"}},
    {"cases",
     {"core", "io", "soil", "interface", "guidelines", "drivers", "pipeline", "pipeline/results",
      "uq", "calibration", "dem"}},
    {"calibration", {"core", "io", "interface", "drivers", "dem"}},
    {"uq", {"core", "io"}},
    {"report",
     {"core", "io", "soil", "interface", "guidelines", "drivers", "pipeline", "pipeline/results",
      "cases", "calibration", "uq"}},
    {"app",
     {"core", "io", "soil", "interface", "guidelines", "drivers", "pipeline", "pipeline/results",
      "cases", "calibration", "uq", "report", "app", "dem"}},
};

// Third-party headers reserved to some modules (prefix of the <...> include).
// The app may use everything (docs/design.md), so it owns every library too.
const std::map<std::string, std::set<std::string>> kLibraryOwners = {
    {"petsc", {"pipeline", "app"}},      {"cvode", {"interface", "app"}},
    {"sundials", {"interface", "app"}},  {"sunlinsol", {"interface", "app"}},
    {"sunmatrix", {"interface", "app"}}, {"nvector", {"interface", "app"}},
    {"gsl", {"calibration", "app"}},     {"yaml-cpp", {"io", "cases", "app"}},
};

// The module a path under src/ (a file's folder, or the folder part of an include) belongs to:
// the longest table entry it starts with ("pipeline/results/x" is in pipeline/results, not in
// pipeline); "" when none.
std::string module_of(const std::string& dir) {
  std::string best;
  for (const auto& entry : kAllowedModules) {
    const std::string& m = entry.first;
    if ((dir == m || dir.rfind(m + "/", 0) == 0) && m.size() > best.size()) best = m;
  }
  return best;
}

std::set<std::string> violations_in(const fs::path& file, const std::string& module) {
  static const std::regex local(R"(^\s*#\s*include\s*"([a-z_/]+)/[^/"]+")");
  static const std::regex system(R"(^\s*#\s*include\s*<([a-z_\-]+))");
  std::set<std::string> bad;
  std::ifstream in(file);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    std::smatch m;
    const std::string where = file.string() + ":" + std::to_string(n) + ": ";
    if (std::regex_search(line, m, local)) {
      std::string target = module_of(m[1]);
      if (target.empty()) target = std::string(m[1]).substr(0, std::string(m[1]).find('/'));
      const auto& allowed = kAllowedModules.at(module);
      if (target != module && !allowed.count(target)) bad.insert(where + line);
    } else if (std::regex_search(line, m, system)) {
      const auto owner = kLibraryOwners.find(m[1]);
      if (owner != kLibraryOwners.end() && !owner->second.count(module)) bad.insert(where + line);
    }
  }
  return bad;
}

TEST(DependencyRule, SourceModulesIncludeOnlyWhatTheyMayUse) {
  const fs::path src = fs::path(ASPI_SOURCE_DIR) / "src";
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(src)) {
    const auto ext = entry.path().extension();
    if (ext != ".hpp" && ext != ".cpp") continue;
    const std::string module =
        module_of(entry.path().parent_path().lexically_relative(src).generic_string());
    ASSERT_FALSE(module.empty()) << entry.path() << " is in no module of the table";
    ++files;
    for (const auto& v : violations_in(entry.path(), module)) ADD_FAILURE() << v;
  }
  EXPECT_GT(files, 20);
}

TEST(DependencyRule, EveryModuleFolderIsInTheTable) {
  const fs::path src = fs::path(ASPI_SOURCE_DIR) / "src";
  for (const auto& entry : fs::recursive_directory_iterator(src))
    if (entry.is_directory())
      EXPECT_TRUE(kAllowedModules.count(entry.path().lexically_relative(src).generic_string()))
          << entry.path() << " is not in design.md's dependency table";
}

TEST(DependencyRule, ModulesDependWithoutCycles) {
  // Depth-first search over the table: no module may reach itself through the ones it may use.
  std::map<std::string, int> state;  // 0 unvisited, 1 on the path, 2 done
  std::function<bool(const std::string&)> acyclic = [&](const std::string& m) {
    if (state[m] == 1) return false;
    if (state[m] == 2 || !kAllowedModules.count(m)) return true;
    state[m] = 1;
    for (const auto& d : kAllowedModules.at(m))
      if (d != m && !acyclic(d)) return false;
    state[m] = 2;
    return true;
  };
  for (const auto& entry : kAllowedModules)
    EXPECT_TRUE(acyclic(entry.first)) << "a cycle through " << entry.first;
}

// dem_reference/ may use aspi::core and aspi::io (units, YAML input with locations, run
// directories, JSON, VTU, stop signals) but nothing of the physics modules or the app.
TEST(DependencyRule, DemReferenceUsesOnlyCoreAndIoFromSrc) {
  const fs::path dem = fs::path(ASPI_SOURCE_DIR) / "dem_reference";
  if (!fs::exists(dem)) GTEST_SKIP() << "no dem_reference/ yet";
  static const std::regex src_include(
      R"(^\s*#\s*include\s*"(soil|interface|guidelines|drivers|pipeline|calibration|uq|app|cases|report)/)");
  static const std::regex core_or_io(R"(^\s*#\s*include\s*"(core|io)/)");
  int files = 0, uses = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dem)) {
    const auto ext = entry.path().extension();
    if (ext != ".hpp" && ext != ".cpp") continue;
    ++files;
    std::ifstream in(entry.path());
    std::string line;
    while (std::getline(in, line)) {
      EXPECT_FALSE(std::regex_search(line, src_include)) << entry.path() << ": " << line;
      if (std::regex_search(line, core_or_io)) ++uses;
    }
  }
  EXPECT_GT(files, 20);
  EXPECT_GT(uses, 0) << "dem_reference/ reads its cases through aspi::core and aspi::io";
}

// The copies dem_reference/ once kept of core and io (unit parser, YAML file checks, run
// manifest, stop signals, checksum) stay gone: one implementation each, in src/.
TEST(DependencyRule, DemReferenceKeepsNoCopiesOfCoreOrIo) {
  const fs::path dem = fs::path(ASPI_SOURCE_DIR) / "dem_reference" / "dem";
  for (const char* name : {"quantity", "input_file", "run_manifest", "stop_signals", "checksum"})
    for (const char* ext : {".hpp", ".cpp"})
      EXPECT_FALSE(fs::exists(dem / (std::string(name) + ext))) << name << ext;
}

}  // namespace
