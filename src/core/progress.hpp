// Progress of a long computation: a one-line bar on a terminal, plain log lines elsewhere.
#pragma once

#include <ostream>
#include <string>

namespace aspi::core {

/// Where a computation stands; the caller fills it after every converged increment.
struct ProgressState {
  int step = 0;               ///< converged increments so far (-)
  int stage = 0;              ///< current stage, 1-based (-)
  int stages = 0;             ///< number of stages (-)
  std::string stage_name;     ///< name of the current stage
  double lambda = 0.0;        ///< load factor within the stage (-), 0..1
  int cycle = 0;              ///< current load cycle, 1-based; 0 outside cycles (-)
  int cycles = 0;             ///< number of load cycles; 0 when the run has none (-)
  int newton_iterations = 0;  ///< Newton iterations of the last increment (-)
  double fraction = 0.0;      ///< share of the whole run done (-), 0..1
  double elapsed_s = 0.0;     ///< wall time since the start (s)
};

/// Remaining time (s) by linear extrapolation of `elapsed_s` over `fraction` done; NaN when
/// nothing is done yet (fraction <= 0) or the inputs are not finite.
double eta_seconds(double fraction, double elapsed_s);

/// A duration for people: "45s", "3m05s", "2h07m"; "--" for NaN or negative.
std::string format_duration(double seconds);

/// The words of a progress report without bar: "stage 2/3 heat, load factor 0.450, step 123,
/// 3 Newton iterations, ETA 1m05s" (cycle k/N instead of the load factor inside cycles).
std::string progress_text(const ProgressState& state);

/// One terminal line of `width` characters at most: "[=====>     ]  42% " followed by
/// progress_text (cut to the width).
std::string progress_bar_line(const ProgressState& state, int width = 100);

/// Reports progress in one of three ways: a bar redrawn in place on a terminal (at most ten
/// times a second), a plain log line every `log_interval_s` seconds of the run's own clock
/// (ProgressState::elapsed_s) otherwise, or nothing (--quiet).
class Progress {
 public:
  enum class Mode { bar, log, silent };

  /// `bar` draws on `terminal` (std::cerr, as wide as the terminal, when null; 100 characters
  /// otherwise); `log` writes through core::log_info.
  explicit Progress(Mode mode, double log_interval_s = 5.0, std::ostream* terminal = nullptr);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// silent when `quiet` (or the log level is quiet); bar when stderr is a terminal; else log.
  static Mode mode_for(bool quiet);

  void update(const ProgressState& state);
  /// Clears the bar, so later lines start clean; idempotent (the destructor calls it).
  void finish();
  /// Log lines written so far (log mode).
  int lines() const { return lines_; }

 private:
  Mode mode_;
  double log_interval_s_;
  std::ostream* terminal_;
  double last_s_ = -1e300;  // elapsed_s of the last line or redraw
  int lines_ = 0;
  int width_ = 0;  // bar width in characters (0: not yet known)
  bool drawn_ = false, finished_ = false;
  ProgressState last_;
};

}  // namespace aspi::core
