// Exit codes and one-line messages for exceptions escaping a command.
#include "core/error_report.hpp"

#include "core/logger.hpp"

#include <stdexcept>

#include "core/errors.hpp"
#include "core/quantity.hpp"

namespace aspi::core {

int exit_code_for(const std::exception_ptr& error, Phase phase) {
  try {
    std::rethrow_exception(error);
  } catch (const core::InputError&) {
    return core::kExitInput;
  } catch (const core::QuantityError&) {
    return core::kExitInput;
  } catch (const std::invalid_argument&) {
    return phase == Phase::input ? core::kExitInput : core::kExitComputation;
  } catch (const core::ComputationError&) {
    return core::kExitComputation;
  } catch (const std::runtime_error&) {
    return phase == Phase::output ? core::kExitInput : core::kExitComputation;
  } catch (...) {
    return core::kExitComputation;
  }
}

std::string one_line_message(const std::exception_ptr& error) {
  std::string message;
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    message = e.what();
  } catch (...) {
    message = "unknown error";
  }
  for (char& c : message)
    if (c == '\n' || c == '\r') c = ' ';
  return message;
}

int report_failure(const std::exception_ptr& error, Phase phase) {
  core::log_error(one_line_message(error));
  return exit_code_for(error, phase);
}

}  // namespace aspi::core
