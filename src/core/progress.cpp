// Progress bar and progress log lines: pure formatting functions and a small throttled reporter.
#include "core/progress.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "core/logger.hpp"

namespace aspi::core {

namespace {

constexpr double kRedrawInterval_s = 0.1;  // a terminal bar at most ten times a second

/// Columns of the terminal on stderr less one (the cursor), 100 when unknown.
int terminal_width() {
  winsize w{};
  if (::ioctl(::fileno(stderr), TIOCGWINSZ, &w) == 0 && w.ws_col > 20) return w.ws_col - 1;
  return 100;
}

std::string fixed(double value, int decimals) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

}  // namespace

double eta_seconds(double fraction, double elapsed_s) {
  if (!std::isfinite(fraction) || !std::isfinite(elapsed_s) || !(fraction > 0.0))
    return std::nan("");
  return elapsed_s * (1.0 - std::min(fraction, 1.0)) / std::min(fraction, 1.0);
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "--";
  const long s = std::lround(seconds);
  char buffer[48];
  if (s < 60)
    std::snprintf(buffer, sizeof buffer, "%lds", s);
  else if (s < 3600)
    std::snprintf(buffer, sizeof buffer, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  return buffer;
}

std::string progress_text(const ProgressState& st) {
  std::string text = "stage " + std::to_string(st.stage) + "/" + std::to_string(st.stages);
  if (!st.stage_name.empty()) text += " " + st.stage_name;
  if (st.cycles > 0 && st.cycle > 0)
    text += ", cycle " + std::to_string(st.cycle) + "/" + std::to_string(st.cycles);
  else
    text += ", load factor " + fixed(st.lambda, 3);
  text += ", step " + std::to_string(st.step) + ", " + std::to_string(st.newton_iterations) +
          " Newton iteration" + (st.newton_iterations == 1 ? "" : "s");
  text += ", ETA " + format_duration(eta_seconds(st.fraction, st.elapsed_s));
  return text;
}

std::string progress_bar_line(const ProgressState& st, int width) {
  constexpr int kBar = 24;
  const double f = std::isfinite(st.fraction) ? std::clamp(st.fraction, 0.0, 1.0) : 0.0;
  const int filled = static_cast<int>(std::floor(f * kBar));
  std::string bar = "[";
  for (int i = 0; i < kBar; ++i) bar += i < filled ? '=' : (i == filled ? '>' : ' ');
  if (filled >= kBar) bar.back() = '=';
  bar += "] ";
  char percent[16];
  std::snprintf(percent, sizeof percent, "%3d%% ", static_cast<int>(std::floor(100.0 * f)));
  std::string line = bar + percent + progress_text(st);
  if (width > 0 && static_cast<int>(line.size()) > width) line.resize(width);
  return line;
}

Progress::Progress(Mode mode, double log_interval_s, std::ostream* terminal)
    : mode_(mode), log_interval_s_(log_interval_s), terminal_(terminal) {}

Progress::~Progress() { finish(); }

Progress::Mode Progress::mode_for(bool quiet) {
  if (quiet || Logger::level() == LogLevel::quiet) return Mode::silent;
  return ::isatty(::fileno(stderr)) ? Mode::bar : Mode::log;
}

void Progress::update(const ProgressState& state) {
  if (mode_ == Mode::silent || finished_) return;
  last_ = state;
  if (mode_ == Mode::bar) {
    if (drawn_ && state.elapsed_s - last_s_ < kRedrawInterval_s) return;
    std::ostream& out = terminal_ ? *terminal_ : std::cerr;
    if (width_ == 0) width_ = terminal_ ? 100 : terminal_width();
    const std::string line = progress_bar_line(state, width_);
    out << '\r' << line
        << std::string(
               static_cast<std::size_t>(width_) - std::min<std::size_t>(line.size(), width_), ' ')
        << std::flush;
    drawn_ = true;
    last_s_ = state.elapsed_s;
    return;
  }
  if (lines_ > 0 && state.elapsed_s - last_s_ < log_interval_s_) return;
  log_info("  " + progress_text(state));
  ++lines_;
  last_s_ = state.elapsed_s;
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (mode_ == Mode::bar && drawn_) {
    std::ostream& out = terminal_ ? *terminal_ : std::cerr;
    out << '\r' << std::string(static_cast<std::size_t>(width_), ' ') << '\r' << std::flush;
  }
}

}  // namespace aspi::core
