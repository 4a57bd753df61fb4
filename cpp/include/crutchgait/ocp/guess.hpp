// An initial guess: per phase, a time series with named columns (states and controls, any subset), plus
// parameter values. Missing columns are filled from bounds midpoints (the transcription warns, naming them).
#pragma once

#include <limits>
#include <map>
#include <string>
#include <vector>

namespace crutchgait::ocp {

struct PhaseGuess {
  std::vector<double> time;                            ///< strictly increasing; may be empty
  std::map<std::string, std::vector<double>> columns;  ///< each the length of `time`
  /// Initial and final times; when NaN they come from `time` (front/back), else from the time bounds.
  double t0 = std::numeric_limits<double>::quiet_NaN();
  double tf = std::numeric_limits<double>::quiet_NaN();
};

struct Guess {
  std::vector<PhaseGuess> phases;  ///< may be shorter than the problem's phases (missing → midpoints)
  std::map<std::string, double> parameters;
};

}  // namespace crutchgait::ocp
