// Optimal control problems with known analytic solutions: the verification suite of the engine, used by the
// tests and the benchmarks (C++ and, through the crutchgait_test_support module, Python).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "crutchgait/ocp/guess.hpp"
#include "crutchgait/ocp/problem.hpp"

namespace crutchgait::testing {

using ocp::Guess;
using ocp::Problem;

struct TestProblem {
  std::string name, description;
  Problem problem;
  Guess guess;
  double objective = 0.0;                                   ///< analytic optimal objective
  double final_time = 0.0;                                  ///< analytic final time (fixed or optimal)
  std::function<Eigen::VectorXd(double)> states, controls;  ///< analytic trajectories
  std::map<std::string, double> parameters;                 ///< analytic parameter values
};

/// min_energy, lqr, lqr_parameter, bryson_denham, brachistochrone, data_gain, swing_path, swing_control.
std::vector<std::string> testProblemNames();
/// Throws std::invalid_argument for an unknown name (listing the known ones).
TestProblem makeTestProblem(const std::string& name);

struct AnalyticError {
  double objective = 0.0;   ///< |J - J*|
  double final_time = 0.0;  ///< |tf - tf*|
  double states = 0.0;      ///< max |x - x*| over the given state nodes and states
  double controls = 0.0;    ///< max |u - u*| over the given control nodes (first node excluded: see below)
};

/// Errors of a discrete solution against the analytic one. The control at the very first node is left out
/// of `controls`: for the brachistochrone it is singular (v = 0) and not determined by the problem.
AnalyticError analyticError(const TestProblem& problem, const Eigen::VectorXd& state_time,
                            const Eigen::MatrixXd& states, const Eigen::VectorXd& control_time,
                            const Eigen::MatrixXd& controls, double objective, double final_time);

}  // namespace crutchgait::testing
