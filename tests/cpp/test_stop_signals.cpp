// SIGINT and SIGTERM as stop requests: the first is recorded and the process goes on, a second ends it at
// once; nested guards share one request; the previous handlers come back.
#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>

#include "crutchgait/stop_signals.hpp"

using crutchgait::StopOnSignals;
using crutchgait::stopSignal;
using crutchgait::stopSignalName;

namespace {

using Handler = void (*)(int);

Handler currentHandler(int signal) {
  struct sigaction now{};
  sigaction(signal, nullptr, &now);
  return now.sa_handler;
}

}  // namespace

TEST_CASE("a first signal is a request to stop, kept across nested guards, cleared by the next run") {
  CHECK(stopSignal() == 0);
  const Handler sigint_before = currentHandler(SIGINT), sigterm_before = currentHandler(SIGTERM);
  {
    const StopOnSignals run;
    CHECK((currentHandler(SIGINT) != sigint_before));
    CHECK(stopSignal() == 0);
    raise(SIGTERM);
    CHECK(stopSignal() == SIGTERM);
    CHECK(std::strcmp(stopSignalName(), "SIGTERM") == 0);
    {
      const StopOnSignals solve;  // a solver inside the run: the run's request stays
      CHECK(stopSignal() == SIGTERM);
    }
    CHECK(stopSignal() == SIGTERM);
  }
  CHECK(stopSignal() == 0);                          // no guard alive: no request
  CHECK((currentHandler(SIGINT) == sigint_before));  // the previous handlers are back
  CHECK((currentHandler(SIGTERM) == sigterm_before));
  const StopOnSignals next;
  CHECK(stopSignal() == 0);
  raise(SIGINT);
  CHECK(std::strcmp(stopSignalName(), "SIGINT") == 0);
}

TEST_CASE("a second signal ends the process at once, killed by it") {
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    const StopOnSignals run;
    raise(SIGINT);
    raise(SIGINT);
    _exit(0);  // not reached when the second signal ends the process
  }
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGINT);
}
