// SIGINT and SIGTERM as a request to stop: the first one asks the running work to end cleanly (the solver
// stops at its next iteration, the run writes its result with status "interrupted"); a second one ends the
// process at once, killed by that signal as if no handler had been installed.
#pragma once

namespace crutchgait {

/// While alive, SIGINT and SIGTERM request a stop instead of ending the process. Nestable: only the
/// outermost one installs the handlers (clearing any earlier request) and restores the previous handlers
/// when it ends, so a program can cover a whole run while a solver inside it covers only its own solve.
class StopOnSignals {
 public:
  StopOnSignals();
  ~StopOnSignals();
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

 private:
  bool outermost_ = false;
};

/// The signal (SIGINT or SIGTERM) that requested a stop since the outermost live StopOnSignals began; 0 if
/// none, or when no StopOnSignals is alive.
int stopSignal();

/// "SIGINT", "SIGTERM" (stopSignal() in words), or "" when no stop was requested.
const char* stopSignalName();

}  // namespace crutchgait
