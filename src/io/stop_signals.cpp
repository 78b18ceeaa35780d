// Async-signal-safe stop requests: the handler writes one sig_atomic_t, the solver polls it.
#include "io/stop_signals.hpp"

#include <unistd.h>
#include <csignal>

namespace aspi::io {

namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int sig) {
  if (g_signal != 0) _exit(128 + sig);  // second request: stop now
  g_signal = sig;
}

struct sigaction g_previous_int {
}, g_previous_term{};

}  // namespace

StopSignals::StopSignals() {
  g_signal = 0;
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &g_previous_int);
  sigaction(SIGTERM, &action, &g_previous_term);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
}

bool StopSignals::requested() { return g_signal != 0; }

int StopSignals::signal_number() { return static_cast<int>(g_signal); }

}  // namespace aspi::io
