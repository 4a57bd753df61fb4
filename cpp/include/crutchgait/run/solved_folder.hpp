// A result folder read back as a solved problem, for the checks that need the problem itself (replay,
// the physics at any state): its configuration rebuilt, its mesh (a refined one is not the configured one)
// and its NLP iterate as the solution.
#pragma once

#include <memory>
#include <string>

#include "crutchgait/gait/gait_physics.hpp"
#include "crutchgait/gait/problem.hpp"
#include "crutchgait/nlp/ocp_solver.hpp"

namespace crutchgait::run {

/// A result folder's solution on its own problem: the configuration rebuilt from `config.toml` on the mesh
/// `result.json` records, the NLP iterate of `nlp_iterate.csv` as the solution (evaluated, not solved
/// again).
struct SolvedCycle {
  std::unique_ptr<gait::GaitProblem> problem;
  nlp::OcpResult result;
};

/// Throws UserError naming the folder when it lacks its configuration, result.json or iterate, or when the
/// iterate does not belong to the configuration's problem.
SolvedCycle loadSolvedCycle(const std::string& folder);

/// The physics of a result folder's problem (its `config.toml`).
gait::GaitPhysics gaitPhysicsOfFolder(const std::string& folder);

}  // namespace crutchgait::run
