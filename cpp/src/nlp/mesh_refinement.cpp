#include "crutchgait/nlp/mesh_refinement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crutchgait::nlp {

namespace {

MeshPass passOf(int pass, const OcpResult& r, double max_error) {
  const transcription::Mesh& mesh = r.phases.at(0).mesh;
  MeshPass p;
  p.pass = pass;
  p.intervals = mesh.intervals();
  p.collocation_points = mesh.collocationPoints();
  p.min_degree = *std::min_element(mesh.degrees.begin(), mesh.degrees.end());
  p.max_degree = *std::max_element(mesh.degrees.begin(), mesh.degrees.end());
  p.max_error = max_error;
  p.iterations = r.iterations;
  p.seconds = r.nlp.timing.total;
  p.status = r.status_text;
  return p;
}

}  // namespace

transcription::Mesh refinedMesh(const transcription::Mesh& mesh, const std::vector<IntervalError>& errors,
                                const MeshRefinementOptions& options) {
  transcription::Mesh out;
  out.breaks.push_back(mesh.breaks.front());
  for (int k = 0; k < mesh.intervals(); ++k) {
    const double error = errors.at(k).relative_error;
    int parts = 1;
    if (error > options.tolerance) {
      const double wanted = std::pow(error / options.tolerance, 1.0 / (mesh.degrees[k] + 1));
      parts = std::isfinite(wanted) ? std::clamp(static_cast<int>(std::ceil(wanted)), 2, options.max_split)
                                    : options.max_split;
    }
    for (int i = 1; i <= parts; ++i) {
      out.breaks.push_back(i == parts ? mesh.breaks[k + 1]
                                      : mesh.breaks[k] + (mesh.breaks[k + 1] - mesh.breaks[k]) * i / parts);
      out.degrees.push_back(mesh.degrees[k]);
    }
  }
  return out;
}

RefinedSolution refineSolution(const ocp::Problem& problem, OcpResult first, const DynamicsFor& dynamics,
                               const OcpSolveOptions& solve, const MeshRefinementOptions& options,
                               const IntervalErrorOptions& error_options) {
  RefinedSolution out;
  out.result = std::move(first);
  out.errors = intervalErrors(out.result.phases.at(0), dynamics(out.result), error_options);
  out.passes.push_back(passOf(0, out.result, maxRelativeError(out.errors)));
  OcpSolveOptions pass_solve = solve;
  pass_solve.warm_start.reset();
  for (int pass = 1;; ++pass) {
    if (maxRelativeError(out.errors) <= options.tolerance) {
      out.stop_reason = "tolerance met";
      break;
    }
    if (pass > options.max_passes) {
      out.stop_reason = "pass limit";
      break;
    }
    const transcription::Mesh mesh = refinedMesh(out.result.phases.at(0).mesh, out.errors, options);
    if (mesh.intervals() > options.max_intervals) {
      out.stop_reason = "interval limit";
      break;
    }
    OcpResult next = solveOcp(problem, {mesh}, guessFromSolution(out.result, {mesh}), pass_solve);
    if (!next.success) {
      out.passes.push_back(passOf(pass, next, std::numeric_limits<double>::infinity()));
      out.stop_reason = "pass " + std::to_string(pass) + " did not converge: " + next.status_text;
      break;
    }
    out.errors = intervalErrors(next.phases.at(0), dynamics(next), error_options);
    out.passes.push_back(passOf(pass, next, maxRelativeError(out.errors)));
    out.result = std::move(next);
  }
  return out;
}

}  // namespace crutchgait::nlp
