// SIGINT and SIGTERM become a polled stop request while StopSignals is alive, and only then.
#include "io/stop_signals.hpp"

#include <gtest/gtest.h>

#include <csignal>

namespace {

using aspi::io::StopSignals;

TEST(StopSignals, RecordsTheSignalInsteadOfDying) {
  {
    const StopSignals signals;
    EXPECT_FALSE(StopSignals::requested());
    std::raise(SIGTERM);
    EXPECT_TRUE(StopSignals::requested());
    EXPECT_EQ(StopSignals::signal_number(), SIGTERM);
  }
  {
    const StopSignals signals;  // a new guard starts clean
    EXPECT_FALSE(StopSignals::requested());
    std::raise(SIGINT);
    EXPECT_EQ(StopSignals::signal_number(), SIGINT);
  }
}

TEST(StopSignals, RestoresThePreviousHandlers) {
  struct sigaction before {};
  sigaction(SIGINT, nullptr, &before);
  { const StopSignals signals; }
  struct sigaction after {};
  sigaction(SIGINT, nullptr, &after);
  EXPECT_EQ(before.sa_handler, after.sa_handler);
}

}  // namespace
