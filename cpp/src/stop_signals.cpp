#include "crutchgait/stop_signals.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>

namespace crutchgait {

namespace {

std::atomic<int> g_signal{0};  // the signal of the first request, 0 while none
std::atomic<int> g_depth{0};   // live StopOnSignals objects
struct sigaction g_previous_sigint{}, g_previous_sigterm{};

static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

void setHandler(int signal, void (*handler)(int), struct sigaction* previous) {
  struct sigaction action{};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  sigaction(signal, &action, previous);
}

extern "C" void onStopSignal(int signal) {
  int none = 0;
  if (g_signal.compare_exchange_strong(none, signal)) {
    static const char message[] =
        "\nstop requested: finishing the current step and keeping its result (a second signal ends the "
        "process at once, without it)\n";
    const ssize_t written = write(STDERR_FILENO, message, sizeof message - 1);
    static_cast<void>(written);
    return;
  }
  setHandler(signal, SIG_DFL, nullptr);
  raise(signal);  // delivered when this handler returns: the default action ends the process
}

}  // namespace

StopOnSignals::StopOnSignals() : outermost_(g_depth.fetch_add(1) == 0) {
  if (!outermost_) return;
  g_signal.store(0);
  setHandler(SIGINT, onStopSignal, &g_previous_sigint);
  setHandler(SIGTERM, onStopSignal, &g_previous_sigterm);
}

StopOnSignals::~StopOnSignals() {
  if (outermost_) {
    sigaction(SIGINT, &g_previous_sigint, nullptr);
    sigaction(SIGTERM, &g_previous_sigterm, nullptr);
  }
  g_depth.fetch_sub(1);
}

int stopSignal() {
  return g_depth.load() > 0 ? g_signal.load() : 0;
}

const char* stopSignalName() {
  switch (stopSignal()) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "";
  }
}

}  // namespace crutchgait
