#include "crutchgait/run/memory_estimate.hpp"

#include <cmath>
#include <sstream>

#include "crutchgait/gait/problem.hpp"
#include "crutchgait/transcription/transcription.hpp"

namespace crutchgait::run {

namespace {

NlpSize transcribedSize(gait::GaitConfig config, int intervals, const std::string& base_dir) {
  config.mesh.intervals = intervals;
  const std::unique_ptr<gait::GaitProblem> problem = gait::buildGaitProblem(config, base_dir);
  transcription::TranscriptionOptions options;
  options.scaling = problem->scaling;
  const transcription::Transcription nlp(problem->ocp, {problem->mesh}, problem->guess, options);
  return {static_cast<double>(nlp.variableCount()), static_cast<double>(nlp.constraintCount()),
          static_cast<double>(nlp.jacobianRows().size()), static_cast<double>(nlp.hessianRows().size())};
}

double extrapolated(double at_a, double at_b, int a, int b, int n) {
  return at_a + (at_b - at_a) * (n - a) / (b - a);
}

std::string gigabytes(double bytes) {
  std::ostringstream s;
  s.precision(2);
  s << std::fixed << bytes / 1e9 << " GB";
  return s.str();
}

}  // namespace

NlpSize nlpSizeBound(const ocp::Problem& problem, int intervals, int degree) {
  NlpSize out;
  const double np = static_cast<double>(problem.parameters().size());
  double endpoint_variables = np;
  for (int p = 0; p < problem.phaseCount(); ++p) {
    const ocp::Phase& phase = problem.phase(p);
    const double nx = static_cast<double>(phase.states().size()),
                 nu = static_cast<double>(phase.controls().size());
    const double rows = static_cast<double>(phase.pathConstraints().size());
    const double points = static_cast<double>(intervals) * degree, v = nx + nu + np;
    out.variables += points * (nx + nu) + nx + 2;  // the end state, t0 and tf
    out.constraints += points * (nx + rows);
    out.jacobian_nonzeros += points * (nx * ((degree + 1) * nx + nu + np) + rows * v);
    out.hessian_nonzeros += points * v * (v + 1) / 2;
    endpoint_variables += 2 * nx;
  }
  const double boundary = static_cast<double>(problem.boundaryConstraints().size());
  out.variables += np;
  out.constraints += boundary;
  out.jacobian_nonzeros += boundary * endpoint_variables;
  out.hessian_nonzeros += endpoint_variables * (endpoint_variables + 1) / 2;
  return out;
}

NlpSize nlpSizeOf(const gait::GaitConfig& config, const std::string& base_dir) {
  const int n = config.mesh.intervals;
  if (n <= kExactIntervals) return transcribedSize(config, n, base_dir);
  const int a = kExactIntervals / 2, b = kExactIntervals;
  const NlpSize at_a = transcribedSize(config, a, base_dir), at_b = transcribedSize(config, b, base_dir);
  return {extrapolated(at_a.variables, at_b.variables, a, b, n),
          extrapolated(at_a.constraints, at_b.constraints, a, b, n),
          extrapolated(at_a.jacobian_nonzeros, at_b.jacobian_nonzeros, a, b, n),
          extrapolated(at_a.hessian_nonzeros, at_b.hessian_nonzeros, a, b, n)};
}

double estimatedPeakBytes(const NlpSize& size) {
  // Peak resident memory (GNU time's maximum RSS) of crutchgait-solve through the first iteration
  // (solver.max_iterations = 1, continuation off), 2D torque-driven model, against the Jacobian and
  // Hessian nonzeros of result.json: 50 x 3 intervals x degree: 79 MB at 0.22 M nonzeros; 200 x 5: 451 MB
  // at 1.55 M; 400 x 5: 952 MB at 3.11 M; 200 x 10: 1198 MB at 3.60 M, i.e. 290-360 bytes per nonzero
  // (most of it MUMPS's factor and workspace: Ipopt's default mumps_mem_percent is 1000); the 2.5D MTG
  // model, 100 x 3: 227 MB at 0.82 M (275 bytes per nonzero). One ratio near the largest, plus the
  // program itself, is never below these and errs high by up to 30 %.
  constexpr double kBaseBytes = 20e6, kBytesPerNonzero = 330.0;
  return kBaseBytes + kBytesPerNonzero * (size.jacobian_nonzeros + size.hessian_nonzeros);
}

std::string memoryWarning(const gait::GaitConfig& config, const std::string& base_dir) {
  // The bound needs no taping: most runs are below the warning by it, and their NLP need not be counted.
  const std::unique_ptr<gait::GaitProblem> problem = gait::buildGaitProblem(config, base_dir);
  if (estimatedPeakBytes(nlpSizeBound(problem->ocp, config.mesh.intervals, config.mesh.degree)) <=
      kMemoryWarningBytes)
    return "";
  const NlpSize size = nlpSizeOf(config, base_dir);
  const double bytes = estimatedPeakBytes(size);
  if (bytes <= kMemoryWarningBytes) return "";
  std::ostringstream s;
  s.precision(3);
  s << "this run is estimated to need " << gigabytes(bytes) << " of memory (its NLP: " << size.variables
    << " variables, " << size.jacobian_nonzeros + size.hessian_nonzeros
    << " Jacobian and Hessian nonzeros, from mesh.intervals = " << config.mesh.intervals
    << " x mesh.degree = " << config.mesh.degree
    << "); fewer intervals or a lower degree need less, and solver.max_wall_time bounds its time";
  return s.str();
}

}  // namespace crutchgait::run
