// Constraint and bound violations of an NLP at a point, by name ("<name>[phase, node]" for a
// transcription), largest first: what a result reports as its worst violations.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "crutchgait/transcription/sparse_nlp.hpp"

namespace crutchgait::nlp {

struct Violation {
  std::string name;  ///< "<name>[phase, node]" or a boundary constraint / parameter name
  double value, lower, upper, violation;
};

struct ViolationSummary {
  double max_violation = 0.0;    ///< over every constraint and variable bound (unscaled)
  std::vector<Violation> worst;  ///< the `count` largest, largest first
};

/// Violations of the constraints (g = nlp.constraints(x), given) and variable bounds at x.
ViolationSummary worstViolations(const transcription::SparseNlp& nlp, const Eigen::VectorXd& x,
                                 const Eigen::VectorXd& g, int count);

}  // namespace crutchgait::nlp
