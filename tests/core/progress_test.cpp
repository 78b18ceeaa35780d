// Unit tests of core/progress.hpp: the formatting functions and the log-line throttle.
#include "core/progress.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/logger.hpp"

namespace aspi::core {
namespace {

ProgressState state() {
  ProgressState s;
  s.step = 123;
  s.stage = 2;
  s.stages = 3;
  s.stage_name = "heat";
  s.lambda = 0.45;
  s.newton_iterations = 3;
  s.fraction = 0.5;
  s.elapsed_s = 65.0;
  return s;
}

TEST(Progress, EtaExtrapolatesLinearly) {
  EXPECT_DOUBLE_EQ(eta_seconds(0.25, 10.0), 30.0);
  EXPECT_DOUBLE_EQ(eta_seconds(1.0, 10.0), 0.0);
  EXPECT_TRUE(std::isnan(eta_seconds(0.0, 10.0)));
  EXPECT_TRUE(std::isnan(eta_seconds(std::nan(""), 10.0)));
}

TEST(Progress, DurationsForPeople) {
  EXPECT_EQ(format_duration(45.2), "45s");
  EXPECT_EQ(format_duration(185.0), "3m05s");
  EXPECT_EQ(format_duration(2 * 3600 + 7 * 60 + 30), "2h07m");
  EXPECT_EQ(format_duration(std::nan("")), "--");
  EXPECT_EQ(format_duration(-1.0), "--");
}

TEST(Progress, TextNamesStageLoadFactorStepNewtonAndEta) {
  EXPECT_EQ(progress_text(state()),
            "stage 2/3 heat, load factor 0.450, step 123, 3 Newton iterations, ETA 1m05s");
  ProgressState c = state();
  c.cycle = 7;
  c.cycles = 100;
  c.newton_iterations = 1;
  EXPECT_EQ(progress_text(c),
            "stage 2/3 heat, cycle 7/100, step 123, 1 Newton iteration, ETA 1m05s");
}

TEST(Progress, BarIsFilledByTheFractionAndCutToTheWidth) {
  const std::string line = progress_bar_line(state(), 200);
  EXPECT_EQ(line.rfind("[============>           ]  50% stage 2/3", 0), 0u) << line;
  ProgressState done = state();
  done.fraction = 1.0;
  EXPECT_EQ(progress_bar_line(done, 200).rfind("[========================] 100% ", 0), 0u);
  EXPECT_EQ(progress_bar_line(state(), 40).size(), 40u);
}

TEST(Progress, BarRedrawsInPlaceAndClearsAtTheEnd) {
  std::ostringstream terminal;
  {
    Progress p(Progress::Mode::bar, 5.0, &terminal);
    p.update(state());
    p.finish();
  }
  const std::string out = terminal.str();
  EXPECT_EQ(out.front(), '\r');
  EXPECT_NE(out.find("stage 2/3 heat"), std::string::npos);
  EXPECT_EQ(out.back(), '\r');
  EXPECT_EQ(out.find('\n'), std::string::npos);
}

TEST(Progress, LogLinesOnlyEveryIntervalOfTheRunClock) {
  std::ostringstream log;
  Logger::set_stream(&log);
  Progress p(Progress::Mode::log, 5.0);
  ProgressState s = state();
  for (int i = 0; i <= 80; ++i) {  // 80 steps over 10 s: a line at 0, 5 and 10 s
    s.elapsed_s = 0.125 * i;
    p.update(s);
  }
  Logger::set_stream(nullptr);
  EXPECT_EQ(p.lines(), 3);
  Progress silent(Progress::Mode::silent);
  silent.update(s);
  EXPECT_EQ(silent.lines(), 0);
}

}  // namespace
}  // namespace aspi::core
