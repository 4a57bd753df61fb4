// Built-in continuation of a crutch-gait run: when the direct solve of a configuration is no success, solve
// an easier neighbour — the same patient, pattern, actuation and mesh at the reference speed, stride and
// weight-bearing limits — and step toward the target, warm-starting each stage from the last with primal
// and dual values. All stages share the mesh, so every variable and multiplier carries over
// (nlp/warm_start.hpp); the stride is stretched onto each stage's.
#pragma once

#include <string>
#include <vector>

#include "crutchgait/gait/config.hpp"

namespace crutchgait::gait {

/// What one solve of a run did (the direct solve, the neighbour, each continuation step).
struct SolveStage {
  std::string name;  ///< "direct", "neighbour", "step 1 of 3", ...
  double speed = 0.0, stride = 0.0;
  double injured_foot_max = 0.0, injured_foot_min = 0.0;
  int iteration_limit = 0;
  int iterations = 0;
  double seconds = 0.0;
  std::string status;  ///< the stage's status in words (GaitResult::status)
  bool success = false;
  std::string warm_start;  ///< how its warm start mapped; empty for a cold start
};

/// The stages of a continuation toward `target`: the neighbour first, then stages whose speed, stride and
/// weight-bearing limits move in equal steps to the target's — as few as keep each step within 25 % of
/// speed and stride and 0.1 body weights of a limit — the target itself last. Empty when the target already
/// is its own neighbour (nothing easier to start from).
std::vector<GaitConfig> continuationPath(const GaitConfig& target);

/// The number of steps from `from` to `to` under that rule (at least 1).
int continuationSteps(const GaitConfig& from, const GaitConfig& to);

/// When a direct solve under continuation has lost its way: its (scaled) constraint violation has not once
/// fallen below `violation` within its first `iterations` iterations. On the robustness grid the solves that
/// did so needed 600 iterations and more; every other solve was below 0.5 by then.
struct StallRule {
  int iterations = 100;
  double violation = 10.0;
  bool stalled(int iteration, double least_violation) const {
    return iteration >= iterations && least_violation > violation;
  }
};
inline constexpr StallRule kStallRule{};

/// Convergence tolerance of the stages before the target: they only need to bring the next stage close.
inline constexpr double kIntermediateTolerance = 1e-3;

/// A stage's record before it is solved: its name and the configuration's values.
SolveStage stageOf(const GaitConfig& config, std::string name, int iteration_limit);

/// One line per stage for summaries: "direct: 200 iterations, maximum iterations exceeded (...)".
std::string describeStages(const std::vector<SolveStage>& stages);

}  // namespace crutchgait::gait
