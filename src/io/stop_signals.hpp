// SIGINT and SIGTERM ask a long run to stop cleanly (checkpoint, then exit) instead of dying.
#pragma once

namespace aspi::io {

/// Installs SIGINT and SIGTERM handlers that only record the request, for the lifetime of the
/// object; the previous handlers come back afterwards. A second signal while a stop is pending
/// ends the process at once (the user insists).
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// True once SIGINT or SIGTERM arrived.
  static bool requested();
  /// The signal that asked (0 if none): the exit code of an interrupted run is 128 + it.
  static int signal_number();
};

}  // namespace aspi::io
