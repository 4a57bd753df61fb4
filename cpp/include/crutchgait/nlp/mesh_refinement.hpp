// h mesh refinement driven by the interval error estimate (interval_error.hpp): every interval whose error
// exceeds the tolerance is split into equal parts, as many as its error asks for at the collocation's local
// order (an interval of degree N has a local error of order h^(N+1)), and the problem is solved again on the
// new mesh from the previous solution sampled onto it. Existing breaks stay, so breaks a problem relies on
// (e.g. the contact schedule's window edges) stay breaks.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "crutchgait/nlp/interval_error.hpp"
#include "crutchgait/nlp/ocp_solver.hpp"
#include "crutchgait/transcription/mesh.hpp"

namespace crutchgait::nlp {

struct MeshRefinementOptions {
  double tolerance = 1e-3;  ///< largest relative interval error accepted
  int max_passes = 3;       ///< refined solves after the first
  int max_intervals = 500;  ///< a pass that would exceed it is not made
  int max_split = 4;        ///< parts an interval is split into at most in one pass
};

/// One solve of a refinement: its mesh, the solve and the error estimate of its solution.
struct MeshPass {
  int pass = 0;  ///< 0 = the first solve
  int intervals = 0, collocation_points = 0;
  int min_degree = 0, max_degree = 0;
  double max_error = 0.0;  ///< of this pass's solution (infinite when not estimated)
  int iterations = 0;
  double seconds = 0.0;
  std::string status;
};

/// The mesh for the next pass: intervals above the tolerance split into
/// clamp(ceil((error / tolerance)^(1 / (N + 1))), 2, max_split) equal parts, the others kept.
transcription::Mesh refinedMesh(const transcription::Mesh& mesh, const std::vector<IntervalError>& errors,
                                const MeshRefinementOptions& options);

/// The dynamics an error estimate integrates for a solution of the problem (e.g. phaseDynamics, or a
/// physical model for implicit formulations).
using DynamicsFor = std::function<StateDerivative(const OcpResult&)>;

struct RefinedSolution {
  OcpResult result;                   ///< the last converged pass's
  std::vector<IntervalError> errors;  ///< its interval errors
  std::vector<MeshPass> passes;       ///< every pass, the first solve included
  std::string stop_reason;  ///< "tolerance met", "pass limit", "interval limit", "pass N failed: ..."
  bool converged() const { return stop_reason == "tolerance met"; }
};

/// Refines from `first` (a converged solve of `problem` on its mesh) until every interval meets the
/// tolerance, the pass or interval limit is reached, or a pass does not converge (then the previous pass is
/// the result). `solve` is used for every pass (its warm_start is ignored: each pass starts from the previous
/// solution sampled onto the new mesh). `error_options` chooses the compared states.
RefinedSolution refineSolution(const ocp::Problem& problem, OcpResult first, const DynamicsFor& dynamics,
                               const OcpSolveOptions& solve, const MeshRefinementOptions& options,
                               const IntervalErrorOptions& error_options = {});

}  // namespace crutchgait::nlp
