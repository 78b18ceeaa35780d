// `aspi-dem run`: reader -> output directory check -> the case's virtual test in the run frame.
#include "dem/case_run.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "dem/run_frame.hpp"
#include "dem/virtual_tests.hpp"

namespace aspi::dem {

namespace {

namespace fs = std::filesystem;

/// Why `out` cannot be the output directory (empty when it can): empty, an existing file, or
/// not creatable or writable (the nearest existing folder above it is checked).
std::string output_directory_problem(const std::string& out) {
  if (out.empty()) return "--out is empty (an unset shell variable?); give a directory";
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec))
    return "--out '" + out + "' exists and is not a directory";
  fs::path existing = fs::absolute(out, ec);
  while (!existing.empty() && !fs::exists(existing, ec) && existing != existing.parent_path())
    existing = existing.parent_path();
  if (!fs::is_directory(existing, ec))
    return "--out: cannot create '" + out + "': '" + existing.string() + "' is not a directory";
  if (::access(existing.c_str(), W_OK | X_OK) != 0)
    return "--out: cannot write '" + out + "': '" + existing.string() + "' is not writable (" +
           std::strerror(errno) + ")";
  return "";
}

/// The virtual test of the case's kind (its driver checks the case again: invalid_argument).
std::unique_ptr<VirtualTest> make_run(const CaseSpec& c) {
  if (c.kind == "triaxial") return make_triaxial_run(c);
  if (c.kind == "pullout") return make_pullout_run(c);
  return make_direct_shear_run(c);
}

}  // namespace

int run_case(const std::string& case_path, const std::string& out_dir, bool resume, int threads,
             std::uintmax_t input_limit) {
  // 1. The case file (bad input: file:line:col: key: what, exit 2).
  CaseSpec c;
  try {
    c = read_case(case_path, input_limit);
  } catch (const CaseError& e) {
    std::cerr << "aspi-dem run: " << e.what() << "\n";
    return 2;
  }
  if (const std::string problem = output_directory_problem(out_dir); !problem.empty()) {
    std::cerr << "aspi-dem run: " << problem << "\n";
    return 2;
  }
  if (threads > 0) c.threads = threads;
  if (resume && c.kind == "triaxial") {
    std::cerr << "aspi-dem run: --resume is not available for kind: triaxial\n";
    return 2;
  }
  // 2. Its virtual test, run in the frame shared by every kind.
  std::unique_ptr<VirtualTest> test;
  try {
    test = make_run(c);
  } catch (const std::invalid_argument& e) {
    std::cerr << "aspi-dem run: " << case_path << ": " << e.what() << "\n";
    return 2;
  }
  return run_virtual_test(*test, c, RunRequest{case_path, out_dir, resume});
}

}  // namespace aspi::dem
