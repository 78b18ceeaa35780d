// Prepares (reads and checks) and runs cases, one at a time or several in parallel threads.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cases/case_file.hpp"
#include "drivers/direct_shear.hpp"
#include "drivers/pullout.hpp"
#include "drivers/pullout_metrics.hpp"
#include "interface/cns_interface_model.hpp"

namespace aspi::cases {

/// A case whose whole input has been read and checked: nothing is left that can fail on input.
struct PreparedCase {
  cases::CaseDefinition definition;
  std::shared_ptr<const interface::CnsInterfaceModel> model;  ///< const, shared by threads
  drivers::PulloutSetup pullout;                              ///< pull-out cases
  drivers::DirectShearSetup direct_shear;                     ///< direct-shear cases
};

/// The outcome of running a prepared case.
struct CaseResult {
  PreparedCase prepared;
  std::vector<drivers::PulloutRecord> pullout;     ///< pull-out history (empty otherwise)
  std::optional<drivers::PulloutMetrics> metrics;  ///< pull-out summary numbers
  std::vector<drivers::ShearRecord> direct_shear;  ///< direct-shear history (empty otherwise)
  double seconds = 0.0;                            ///< wall time of the run (s)
};

/// Reads the case file and builds its model and setup. Throws core::InputError,
/// core::QuantityError or std::invalid_argument for bad input (exit code 2).
PreparedCase prepare_case(const std::filesystem::path& file);
/// The same from an already read definition.
PreparedCase prepare_case(cases::CaseDefinition definition);

/// Runs a prepared case. Throws core::ComputationError naming the case file when the computation
/// fails (exit code 1).
CaseResult run_case(const PreparedCase& prepared);

/// One case of a batch: its result, or the exit code and message of its failure.
struct BatchOutcome {
  std::filesystem::path file;
  std::optional<CaseResult> result;
  int exit_code = 0;    ///< 0 ok, core::kExitInput or core::kExitComputation
  std::string message;  ///< one-line reason when exit_code != 0
};

/// A change made to each case as read, before it is prepared (e.g. another interface model).
using CaseEdit = std::function<void(cases::CaseDefinition&)>;

/// Prepares and runs every file in `threads` std::threads (the model is const and thread safe),
/// longest protocols first, each after `edit` when one is given. Outcomes come back in the order
/// of `files`; failures do not stop the other cases.
std::vector<BatchOutcome> run_cases(const std::vector<std::filesystem::path>& files,
                                    int threads = 2, const CaseEdit& edit = nullptr);

}  // namespace aspi::cases
