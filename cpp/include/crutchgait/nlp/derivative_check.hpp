// Finite-difference check of a SparseNlp's exact derivatives (gradient, Jacobian, Hessian of the
// Lagrangian with given or random multipliers). For users, on any problem; never part of a solve.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "crutchgait/transcription/sparse_nlp.hpp"

namespace crutchgait::nlp {

struct DerivativeCheckOptions {
  double relative_step = 1e-6;  ///< central differences with step h = relative_step * max(1, |x_i|)
  double tolerance = 1e-5;      ///< an entry is wrong when |exact - fd| > tolerance * max(1, |exact|, |fd|)
  unsigned seed = 1;            ///< for the random multipliers and objective factor
  int max_reported = 10;
};

struct DerivativeMismatch {
  std::string what;  ///< "gradient", "jacobian", "hessian"
  std::string row, column;
  double exact, finite_difference, error;  ///< error: relative as in the tolerance test
};

struct DerivativeCheckReport {
  double gradient_error = 0.0, jacobian_error = 0.0, hessian_error = 0.0;  ///< worst relative errors
  int checked_entries = 0;
  /// The worst entries over the tolerance, including entries outside the declared sparsity.
  std::vector<DerivativeMismatch> mismatches;
  bool passed() const { return mismatches.empty(); }
  std::string format() const;
};

/// Checks at `x` (the NLP's initial point when empty).
DerivativeCheckReport checkDerivatives(transcription::SparseNlp& nlp, Eigen::VectorXd x = {},
                                       const DerivativeCheckOptions& options = {});

}  // namespace crutchgait::nlp
