// Solving a crutch-gait configuration end to end: build the problem, solve it with Ipopt, and turn the
// optimal-control result into a GaitResult (trajectories, torques, contact forces) — converged or not.
#pragma once

#include <functional>
#include <ostream>
#include <string>

#include "crutchgait/gait/problem.hpp"
#include "crutchgait/gait/result.hpp"
#include "crutchgait/nlp/ocp_solver.hpp"

namespace crutchgait::gait {

struct GaitSolveOptions {
  std::string base_dir = ".";        ///< resolves relative files of the configuration
  std::ostream* progress = nullptr;  ///< progress lines (iteration, objective, infeasibilities, elapsed)
  int progress_every = 10;
  std::string stop_file;  ///< the solve stops cleanly when this file appears
  std::function<bool(const nlp::IterationRecord&)> on_iteration;  ///< return false to stop
};

/// Ipopt options of a configuration (tolerance, iteration limit, linear solver, Hessian, pass-through).
nlp::IpoptOptions ipoptOptionsFor(const GaitConfig& config);

/// Build, solve, post-process. Never throws for solver failures (the result carries the status); throws
/// crutchgait::UserError for configurations that cannot be built.
GaitResult solveGait(const GaitConfig& config, const GaitSolveOptions& options = {});

/// Post-processing of any OCP result of a gait problem (also of a failed or interrupted one).
GaitResult gaitResultFrom(const GaitProblem& problem, const nlp::OcpResult& ocp);

/// The software versions recorded in every result.
std::map<std::string, std::string> versions();

}  // namespace crutchgait::gait
