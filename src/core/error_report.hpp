// Maps exceptions to the exit codes of docs/design.md and one-line messages for stderr.
#pragma once

#include <exception>
#include <string>

namespace aspi::core {

/// Which phase of a command an exception came from: bad input (reading, checking, setting up)
/// maps std::invalid_argument to exit code 2; the computation maps everything but
/// core::InputError to exit code 1.
enum class Phase { input, computation, output };

/// Exit code for an exception thrown in `phase`:
/// - core::InputError, core::QuantityError: 2 in every phase;
/// - std::invalid_argument: 2 in the input phase, 1 otherwise (a programming or numerical error);
/// - core::ComputationError: 1;
/// - other std::runtime_error: 1, except in the output phase, where it is an unwritable --out (2);
/// - anything else: 1.
int exit_code_for(const std::exception_ptr& error, Phase phase);

/// The exception's message on one line (line breaks replaced by spaces); "unknown error" for a
/// non-standard exception.
std::string one_line_message(const std::exception_ptr& error);

/// Logs the exception's one-line message as an error and returns its exit code for `phase`.
int report_failure(const std::exception_ptr& error, Phase phase);

}  // namespace aspi::core
