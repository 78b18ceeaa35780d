// The aspi-dem command line: `bench` (particle-steps per second) and `run CASE.yaml --out DIR`.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

#include "dem/bench.hpp"
#include "dem/case_run.hpp"

namespace {

/// How the engine was compiled, for the bench line: "native" with ASPI_DEM_NATIVE (-march=native),
/// else "default".
#ifdef ASPI_DEM_NATIVE
constexpr const char* kBuild = "native";
#else
constexpr const char* kBuild = "default";
#endif

const char* const kRunUsage =
    "usage: aspi-dem run CASE.yaml --out DIR [--resume] [--threads N] [--max-input-mb M]\n"
    "  -o, --out DIR    output directory: history.csv, summary.json, snapshots/, checkpoint.bin\n"
    "  --resume         continue from DIR/checkpoint.bin (direct shear, pull-out)\n"
    "  -j, --threads N  threads (replaces the case's `threads:`)\n"
    "  --max-input-mb M largest case file read, in MB (default 4)\n"
    "  -h, --help       this help\n"
    "kinds: direct_shear (periodic or rigid box), triaxial, pullout\n"
    "examples:\n"
    "  aspi-dem run dem_reference/cases/shear_rough_reduced.yaml --out runs/dem_rough\n"
    "  aspi-dem run dem_reference/cases/pullout_rough_reduced.yaml --out runs/dem_pullout\n";

const char* const kBenchUsage =
    "usage: aspi-dem bench [--particles N] [--threads N] [--physics linear|full] [--steps S]\n"
    "                      [--skin RATIO]\n"
    "  --skin RATIO     Verlet skin over the largest radius (default 0.2)\n"
    "  -h, --help       this help\n"
    "prints one JSON line (particle_steps_per_second, ...); a benchmark, not a test.\n"
    "example:\n"
    "  aspi-dem bench --particles 20000 --threads 2\n";

int usage(int code = 2) {
  std::fputs("aspi-dem: the embedded DEM engine of aspi (virtual laboratory tests)\n\n",
             code == 0 ? stdout : stderr);
  std::fputs(kRunUsage, code == 0 ? stdout : stderr);
  std::fputs("\n", code == 0 ? stdout : stderr);
  std::fputs(kBenchUsage, code == 0 ? stdout : stderr);
  return code;
}

bool is_help(const std::string& arg) { return arg == "--help" || arg == "-h"; }

int run(int argc, char** argv) {
  std::string case_path;
  std::string out;
  bool resume = false;
  int threads = 0;
  double max_input_mb = static_cast<double>(aspi::dem::kDefaultInputSizeLimit) / (1u << 20);
  bool out_given = false;
  for (int a = 2; a < argc; ++a) {
    const std::string arg = argv[a];
    if (is_help(arg)) {
      std::fputs(kRunUsage, stdout);
      return 0;
    }
    if ((arg == "--out" || arg == "-o") && a + 1 < argc) {
      out = argv[++a];
      out_given = true;
    } else if (arg == "--max-input-mb" && a + 1 < argc) {
      const std::string val = argv[++a];
      char* end = nullptr;
      max_input_mb = std::strtod(val.c_str(), &end);
      if (end == val.c_str() || *end != '\0' || !(max_input_mb >= 0.001 && max_input_mb <= 1e6)) {
        std::cerr << "aspi-dem run: bad value '" << val
                  << "' for --max-input-mb (a number of MB in [0.001, 1e6])\n";
        return 2;
      }
    } else if (arg == "--resume") {
      resume = true;
    } else if ((arg == "--threads" || arg == "-j") && a + 1 < argc) {
      const std::string val = argv[++a];
      try {
        threads = std::stoi(val);
      } catch (const std::exception&) {
        threads = 0;
      }
      if (threads < 1) {
        std::cerr << "aspi-dem run: bad value '" << val << "' for --threads (an integer >= 1)\n";
        return 2;
      }
    } else if (case_path.empty() && arg.rfind("-", 0) != 0) {
      case_path = arg;
    } else {
      std::cerr << "aspi-dem run: unexpected argument " << arg << "\n" << kRunUsage;
      return 2;
    }
  }
  if (out_given && out.empty()) {
    std::cerr << "aspi-dem run: --out is empty (an unset shell variable?); give a directory\n";
    return 2;
  }
  if (case_path.empty() || out.empty()) {
    std::cerr << kRunUsage;
    return 2;
  }
  return aspi::dem::run_case(case_path, out, resume, threads,
                             static_cast<std::uintmax_t>(max_input_mb * (1u << 20)));
}

int bench(int argc, char** argv) {
  aspi::dem::BenchOptions opt;
  for (int a = 2; a < argc; ++a) {
    const std::string key = argv[a];
    if (is_help(key)) {
      std::fputs(kBenchUsage, stdout);
      return 0;
    }
    if (a + 1 >= argc) {
      std::cerr << kBenchUsage;
      return 2;
    }
    const std::string val = argv[++a];
    try {
      if (key == "--particles") {
        opt.particles = std::stoi(val);
      } else if (key == "--threads" || key == "-j") {
        opt.threads = std::stoi(val);
      } else if (key == "--physics") {
        opt.physics = val;
      } else if (key == "--steps") {
        opt.steps = std::stol(val);
      } else if (key == "--skin") {
        opt.skin_ratio = std::stod(val);
      } else {
        std::cerr << "aspi-dem bench: unknown option " << key << "\n";
        return 2;
      }
    } catch (const std::exception&) {
      std::cerr << "aspi-dem bench: bad value '" << val << "' for " << key << "\n";
      return 2;
    }
  }
  aspi::dem::BenchResult r;
  try {
    r = aspi::dem::run_bench(opt);
  } catch (const std::invalid_argument& e) {
    std::cerr << "aspi-dem bench: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "aspi-dem bench: " << e.what() << "\n";
    return 1;
  }
  std::printf(
      "{\"particles\": %d, \"threads\": %d, \"steps\": %ld, \"physics\": \"%s\", "
      "\"contacts_mean\": %.1f, \"pairs_mean\": %.1f, \"rebuilds\": %ld, \"porosity\": %.4f, "
      "\"seconds\": %.3f, \"cpu_seconds\": %.3f, \"build\": \"%s\", "
      "\"particle_steps_per_second\": %.4g}\n",
      r.particles, r.threads, r.steps, opt.physics.c_str(), r.contacts_mean, r.pairs_mean,
      r.rebuilds, r.porosity, r.seconds, r.cpu_seconds, kBuild, r.particle_steps_per_second);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string cmd = argv[1];
  if (is_help(cmd)) return usage(0);
  if (cmd == "bench") return bench(argc, argv);
  if (cmd == "run") return run(argc, argv);
  std::cerr << "aspi-dem: unknown command '" << cmd << "'\n";
  return usage();
}
