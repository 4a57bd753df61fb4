// Solving an ocp::Problem end to end: transcription, Ipopt, and a result in the user's language — named
// trajectories, objective by term, worst constraint violations as "<name>[phase, node]".
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "crutchgait/nlp/ipopt_solver.hpp"
#include "crutchgait/nlp/violations.hpp"
#include "crutchgait/nlp/warm_start.hpp"
#include "crutchgait/ocp/guess.hpp"
#include "crutchgait/ocp/problem.hpp"
#include "crutchgait/transcription/transcription.hpp"

namespace crutchgait::nlp {

/// One phase of a solution: states at the M + 1 state nodes, controls at the M collocation points, with
/// the mesh they live on so they can be interpolated by their LGR polynomials.
struct PhaseSolution {
  std::string name;
  transcription::Mesh mesh;
  double t0 = 0.0, tf = 0.0;
  Eigen::VectorXd time;          ///< M + 1 state node times
  Eigen::VectorXd control_time;  ///< M collocation times
  Eigen::MatrixXd states;        ///< (M + 1) x states
  Eigen::MatrixXd controls;      ///< M x controls
  Eigen::MatrixXd path;          ///< M x path constraints: their values
  std::vector<std::string> state_names, control_names, path_names;

  /// States / controls at time t from the interval's Lagrange polynomial (controls: on the collocation
  /// points, extrapolated to the interval end).
  Eigen::VectorXd stateAt(double t) const;
  Eigen::VectorXd controlAt(double t) const;
  int stateColumn(const std::string& name) const;
  int controlColumn(const std::string& name) const;
};

struct OcpResult {
  SolveStatus status = SolveStatus::Error;
  std::string status_text;
  bool success = false;
  double objective = 0.0;
  int iterations = 0;
  std::vector<PhaseSolution> phases;
  std::map<std::string, double> parameters;
  std::vector<transcription::TermValue>
      objective_terms;                      ///< integral terms then Mayer terms; sum = objective
  std::vector<Violation> worst_violations;  ///< largest first (variable bounds and constraints)
  double max_violation = 0.0;
  transcription::ScalingReport scaling;
  std::vector<std::string> warnings;
  int variables = 0, constraints = 0, jacobian_nonzeros = 0, hessian_nonzeros = 0;
  NlpSolution nlp;         ///< raw solver output: x, multipliers, history, timing, linear solver, stop reason
  NlpIterate iterate;      ///< the final iterate with names and node times: a later solve's warm start
  std::string warm_start;  ///< how this solve's warm start mapped (WarmStart::describe); empty without one
  std::string summary() const;
};

struct OcpSolveOptions {
  transcription::TranscriptionOptions transcription;
  SolverOptions solver;
  int worst_violations = 10;
  /// A previous iterate to start from (warm_start.hpp says what maps): replaces the guess's values of the
  /// entries it maps, and gives Ipopt its multipliers when it maps completely. Not together with
  /// solver.initial_point or solver.dual_start.
  std::optional<NlpIterate> warm_start;
};

/// `meshes`: one per phase or one for all phases.
OcpResult solveOcp(const ocp::Problem& problem, const std::vector<transcription::Mesh>& meshes,
                   const ocp::Guess& guess = {}, const OcpSolveOptions& options = {});

/// Builds the named result for an NLP solution of a transcription (for users driving Ipopt themselves).
OcpResult collectResult(transcription::Transcription& transcription, const NlpSolution& solution,
                        int worst_violations = 10);

/// A guess sampled from a solution at the state nodes of `meshes` (one per phase or one for all; empty =
/// the solution's own meshes): the primal start on another mesh (mesh refinement). On the same meshes,
/// OcpSolveOptions::warm_start = result.iterate starts exactly at the solution, multipliers included.
ocp::Guess guessFromSolution(const OcpResult& result, const std::vector<transcription::Mesh>& meshes = {});

}  // namespace crutchgait::nlp
