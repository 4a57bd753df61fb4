// Small helpers shared by the teaching examples: command line, --check bookkeeping, CSV output.
#pragma once

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "crutchgait/nlp/ocp_solver.hpp"

namespace examples {

/// `[--check] [--csv FILE]`; anything else prints the usage and exits with status 2.
struct Arguments {
  bool check = false;
  std::string csv;
  Arguments(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--check") {
        check = true;
      } else if (a == "--csv" && i + 1 < argc) {
        csv = argv[++i];
      } else {
        std::fprintf(stderr, "unknown argument '%s'; usage: %s [--check] [--csv FILE]\n", a.c_str(), argv[0]);
        std::exit(2);
      }
    }
  }
};

/// Counts failed expectations and prints each; `exitCode()` is what main returns under --check.
struct Checks {
  int failures = 0;
  void expect(bool ok, const std::string& what) {
    if (!ok) ++failures, std::printf("CHECK FAILED: %s\n", what.c_str());
  }
  int exitCode() const {
    std::printf(failures ? "%d check(s) failed\n" : "all checks passed\n", failures);
    return failures ? 1 : 0;
  }
};

/// One row per state node: time, every state, every control (controls live on the collocation points,
/// so the last row, at the final time, has none).
inline void writeCsv(const crutchgait::nlp::PhaseSolution& s, const std::string& path) {
  std::ofstream f(path);
  f.precision(10);
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
  f << "t";
  for (const auto& n : s.state_names) f << ',' << n;
  for (const auto& n : s.control_names) f << ',' << n;
  f << '\n';
  for (int j = 0; j < s.time.size(); ++j) {
    f << s.time[j];
    for (int c = 0; c < s.states.cols(); ++c) f << ',' << s.states(j, c);
    for (int c = 0; c < s.controls.cols(); ++c) {
      f << ',';
      if (j < s.controls.rows()) f << s.controls(j, c);
    }
    f << '\n';
  }
}

}  // namespace examples
