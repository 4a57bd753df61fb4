// How far a collocation solution is from its dynamics, interval by interval (the error estimate of the ph
// mesh refinement of Patterson & Rao 2014, with a variable-step integrator): each mesh interval is
// integrated from its initial state under the interval's control polynomial, and the integrated states are
// compared with the collocation states at the interval's nodes.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "crutchgait/nlp/ocp_solver.hpp"
#include "crutchgait/numerics/dormand_prince.hpp"
#include "crutchgait/ocp/problem.hpp"

namespace crutchgait::nlp {

/// The dynamics an estimate integrates: xdot = f(t, x, u), written into `xdot` (pre-sized to x).
using StateDerivative =
    std::function<void(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& xdot)>;

struct IntervalError {
  int interval = 0;
  double t_start = 0.0, t_end = 0.0;  ///< s
  int degree = 0;
  /// max over the compared states and the interval's nodes of |x_integrated - x| / (1 + max over the
  /// phase of |x|): the relative error of Patterson & Rao.
  double relative_error = 0.0;
  std::string worst_state;      ///< the state with that error
  double absolute_error = 0.0;  ///< |x_integrated - x| of that state at that node, in the state's unit
  int integrator_steps = 0;
  std::string failure;  ///< why the integration stopped early (then relative_error is infinite); else empty
};

struct IntervalErrorOptions {
  std::vector<int> states;  ///< the states compared (indices); empty: all of them
  numerics::OdeOptions integrator;
};

/// The states integrated across interval `k` of `phase` from `start` (at the interval's first node) under
/// the interval's control polynomial: one column per later node of the interval (1..N), NaN past a failure
/// (`statistics` says why, as numerics::integrate).
Eigen::MatrixXd integrateInterval(const PhaseSolution& phase, int k, const Eigen::VectorXd& start,
                                  const StateDerivative& dynamics, const numerics::OdeOptions& options,
                                  numerics::OdeStatistics& statistics);

/// Every interval of `phase`, in order, each integrated from its own collocation state.
std::vector<IntervalError> intervalErrors(const PhaseSolution& phase, const StateDerivative& dynamics,
                                          const IntervalErrorOptions& options = {});

/// The largest relative error of a set of intervals (0 for none).
double maxRelativeError(const std::vector<IntervalError>& errors);

/// The explicit dynamics of phase `phase` of `problem` (its node functions' state derivatives) at the
/// solution's times and parameters, taped once. With implicit dynamics (setImplicitDynamics) these are the
/// state-derivative controls themselves, which the polynomials integrate exactly: such a problem needs the
/// physical dynamics as its own StateDerivative. Chains of integrators driven by the controls (x' = v,
/// v' = u) are integrated exactly by the polynomials (the estimate is round-off). Phases with per-node data
/// are not supported (throws std::invalid_argument).
StateDerivative phaseDynamics(const ocp::Problem& problem, const OcpResult& result, int phase);

}  // namespace crutchgait::nlp
