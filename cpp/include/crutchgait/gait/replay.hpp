// A solved gait cycle checked by forward simulation: the model with its contact laws integrated under the
// solution's controls (physical_dynamics.hpp), interval by interval (the mesh error: each interval from its
// own collocation state) and over the whole cycle from the initial state alone (the drift of an open-loop
// replay: a gait is unstable without feedback, so the drift grows; it says how long the controls alone keep
// the motion).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "crutchgait/gait/problem.hpp"
#include "crutchgait/nlp/interval_error.hpp"
#include "crutchgait/nlp/ocp_solver.hpp"

namespace crutchgait::gait {

/// A result folder's solution on its own problem: the configuration rebuilt from `config.toml`, the NLP
/// iterate of `nlp_iterate.csv` as the solution (evaluated, not solved again).
struct SolvedCycle {
  std::unique_ptr<GaitProblem> problem;
  nlp::OcpResult result;
};

/// Throws UserError naming the folder when it lacks its configuration or iterate, or when the iterate does
/// not belong to the configuration's problem.
SolvedCycle loadSolvedCycle(const std::string& folder);

struct CycleReplay {
  Eigen::VectorXd time;                  ///< the state nodes [s]
  std::vector<std::string> coordinates;  ///< model coordinate names
  Eigen::MatrixXd q, qd;                 ///< integrated from the initial state alone (NaN after a failure)
  Eigen::MatrixXd q_solution;            ///< the collocation's coordinates at the same nodes
  /// Per coordinate the largest |q_integrated - q_solution| over the cycle, or over the part integrated
  /// before a failure (rad or m).
  Eigen::VectorXd drift;
  /// Per coordinate the first time the drift exceeds 1 degree (rotations) or 1 cm (translations); NaN if
  /// never.
  Eigen::VectorXd departure_time;
  std::vector<nlp::IntervalError> intervals;  ///< interval by interval, each from its own initial state
  int integrator_steps = 0;
  std::string failure;  ///< why the whole-cycle integration stopped early; empty when it reached t = T
};

CycleReplay replayCycle(const GaitProblem& problem, const nlp::OcpResult& result);

}  // namespace crutchgait::gait
