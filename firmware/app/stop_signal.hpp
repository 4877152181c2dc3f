// SIGINT and SIGTERM as a request to stop: the handler only sets a flag,
// which the control loop reads once per cycle, stops all motion, and ends
// the run so that the state is saved and the process exits 0. Nothing else
// is safe to do inside a signal handler. A second signal while stopping
// restores the default action, so a stuck stop can still be killed by ^C.
#pragma once

#include <atomic>
#include <cstdint>

namespace autochroma::app {

class StopSignal {
 public:
  // Installs the handlers for SIGINT and SIGTERM (idempotent).
  static void install();
  // The flag the loop polls; set by a signal or by request().
  static const std::atomic<bool>& flag();
  // The signal that set it, 0 if none (or request()).
  static int signalNumber();
  // Steady-clock time (ns since its epoch) the flag was set, 0 if unset.
  static int64_t requestedAtNs();
  // Milliseconds from the request to now (0 if none): the stop's latency.
  static double msSinceRequest();
  static void request();  // as a signal would, for tests and commands
  static void reset();
};

}  // namespace autochroma::app
