// SIGINT and SIGTERM ask an aspi-dem run to stop cleanly (checkpoint, then exit) instead of dying.
#pragma once

namespace aspi::dem {

/// Installs SIGINT and SIGTERM handlers that only record the request, for the lifetime of the
/// object; the previous handlers come back afterwards. A second signal while a stop is pending
/// ends the process at once.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// The signal that asked to stop (0 if none): an interrupted run exits with 128 + it.
  static int signal_number();
};  // class StopSignals

}  // namespace aspi::dem
