// The gait model as an ODE, for checking a solution against its physics: the accelerations follow from
// the forward dynamics of the model under the actuator torques (passive torques included), the pelvis
// residuals and the contact laws' forces at the current state, q'' = M(q)^-1 (tau - h(q, q') + J^T F(q, q')),
// instead of being the collocation's variables. The other states follow their own (integrator) dynamics.
#pragma once

#include <vector>

#include "crutchgait/gait/problem.hpp"
#include "crutchgait/nlp/interval_error.hpp"

namespace crutchgait::gait {

/// x' = f(t, x, u) with the forward dynamics above, taped once at (x0, u0) (any point of the problem).
/// The returned function keeps what it needs of `problem` (the model), not the problem itself.
nlp::StateDerivative physicalDynamics(const GaitProblem& problem, const Eigen::VectorXd& x0,
                                      const Eigen::VectorXd& u0);

/// What the mesh error compares: q and q' (the other states integrate their controls exactly).
nlp::IntervalErrorOptions meshErrorOptions(const GaitProblem& problem);

/// The mesh error of a solved cycle: every interval integrated with physicalDynamics from its initial state
/// under its control polynomials, compared with the collocation states (q and q').
std::vector<nlp::IntervalError> meshErrors(const GaitProblem& problem, const nlp::OcpResult& result);

}  // namespace crutchgait::gait
