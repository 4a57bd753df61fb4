// Why a configuration fails: the problem of a result folder rebuilt from its config.toml and evaluated at the
// folder's final iterate, or the problem of a configuration file at its initial guess; reported as the
// worst violations by name, the active-set diagnosis (rank, dependent rows, active bounds) and, on request,
// the derivative check. One function for both command-line programs (`crutchgait diagnose`,
// `crutchgait-solve --diagnose`).
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "crutchgait/nlp/active_set_diagnosis.hpp"
#include "crutchgait/nlp/derivative_check.hpp"
#include "crutchgait/nlp/violations.hpp"

namespace crutchgait::run {

struct DiagnoseOptions {
  bool derivatives = false;  ///< also compare the exact derivatives with finite differences (dense: slow)
  int worst_violations = 10;
  nlp::ActiveSetOptions active_set;
  nlp::DerivativeCheckOptions derivative_check;

  /// The derivative check at the tolerance of the gait derivative tests, 2e-4 (central differences of the
  /// gait problem's gradients differed from its exact Hessian by up to 3.2e-5 relative on the coarse 2D
  /// case of tests/python/test_diagnose.py at its final iterate).
  DiagnoseOptions() { derivative_check.tolerance = 2e-4; }
};

struct Diagnosis {
  std::string path;   ///< what was diagnosed (result folder or configuration file)
  std::string point;  ///< which point, in words
  /// From the folder's result.json (result folders only; empty / NaN otherwise).
  std::string status;
  double recorded_objective = std::numeric_limits<double>::quiet_NaN();
  double objective = 0.0;             ///< at the point
  std::vector<std::string> warnings;  ///< of rebuilding the point (e.g. guess columns not found)
  nlp::ViolationSummary violations;
  nlp::ActiveSetDiagnosis active_set;
  std::optional<nlp::DerivativeCheckReport> derivatives;
  std::string format() const;
};

/// `result_or_config`: a result folder (or its result.json) or a configuration file. Throws UserError
/// naming the path when it is neither, or when the configuration is invalid.
Diagnosis diagnose(const std::string& result_or_config, const DiagnoseOptions& options = {});

}  // namespace crutchgait::run
