// Unit tests of core/error_report.hpp: exception to exit-code mapping and one-line messages.
#include "core/error_report.hpp"
// Before gtest: <signal.h> (through gtest) defines a macro `si_value`, a parameter name there.
#include "core/quantity.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "core/errors.hpp"

namespace aspi::core {
namespace {

template <class E>
std::exception_ptr make(E e) {
  return std::make_exception_ptr(e);
}

TEST(ErrorReport, InputErrorsAreTwoInEveryPhase) {
  const auto input = make(core::InputError({"a.yaml", 3, 5}, "pipe.diameter", "must be > 0"));
  const auto quantity = make(core::QuantityError("bare number"));
  for (core::Phase phase : {core::Phase::input, core::Phase::computation, core::Phase::output}) {
    EXPECT_EQ(core::exit_code_for(input, phase), 2);
    EXPECT_EQ(core::exit_code_for(quantity, phase), 2);
  }
}

TEST(ErrorReport, InvalidArgumentIsBadInputOnlyWhileReadingInput) {
  const auto e = make(std::invalid_argument("K0 must be > 0"));
  EXPECT_EQ(core::exit_code_for(e, core::Phase::input), 2);
  EXPECT_EQ(core::exit_code_for(e, core::Phase::computation), 1);
}

TEST(ErrorReport, ComputationFailuresAreOne) {
  EXPECT_EQ(core::exit_code_for(make(core::ComputationError("step 3", "no convergence")),
                                core::Phase::computation),
            1);
  EXPECT_EQ(core::exit_code_for(make(std::runtime_error("12 cuts")), core::Phase::computation), 1);
  EXPECT_EQ(core::exit_code_for(make(std::logic_error("bug")), core::Phase::input), 1);
  EXPECT_EQ(core::exit_code_for(make(42), core::Phase::input), 1);
}

TEST(ErrorReport, UnwritableOutputIsTwo) {
  EXPECT_EQ(core::exit_code_for(make(std::runtime_error("cannot write 'x'")), core::Phase::output),
            2);
  EXPECT_EQ(
      core::exit_code_for(make(core::ComputationError("summary", "NaN")), core::Phase::output), 1);
}

TEST(ErrorReport, MessagesAreOneLine) {
  EXPECT_EQ(core::one_line_message(make(std::runtime_error("a\nb\r\nc"))), "a b  c");
  EXPECT_EQ(core::one_line_message(make(core::InputError({"a.yaml", 3, 5}, "k", "bad"))),
            "a.yaml:3:5: key 'k': bad");
  EXPECT_EQ(core::one_line_message(make(42)), "unknown error");
}

}  // namespace
}  // namespace aspi::core
