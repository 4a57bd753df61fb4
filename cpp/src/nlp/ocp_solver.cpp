#include "crutchgait/nlp/ocp_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "crutchgait/progress_phase.hpp"
#include "crutchgait/transcription/lgr.hpp"

namespace crutchgait::nlp {
namespace {

using transcription::Mesh;

/// Interval of normalized time s and the index of its first node.
std::pair<int, int> locate(const Mesh& mesh, double s) {
  int k =
      static_cast<int>(std::upper_bound(mesh.breaks.begin(), mesh.breaks.end(), s) - mesh.breaks.begin()) - 1;
  k = std::clamp(k, 0, mesh.intervals() - 1);
  int first = 0;
  for (int i = 0; i < k; ++i) first += mesh.degrees[i];
  return {k, first};
}

double localTau(const Mesh& mesh, int k, double s) {
  return 2.0 * (s - mesh.breaks[k]) / (mesh.breaks[k + 1] - mesh.breaks[k]) - 1.0;
}

int findName(const std::vector<std::string>& names, const std::string& name, const std::string& kind,
             const std::string& phase) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    throw std::invalid_argument("phase '" + phase + "' solution has no " + kind + " '" + name + "'");
  return static_cast<int>(it - names.begin());
}

}  // namespace

Eigen::VectorXd PhaseSolution::stateAt(double t) const {
  const double s = (t - t0) / (tf - t0);
  const auto [k, first] = locate(mesh, s);
  const auto lgr = transcription::lgrPoints(mesh.degrees[k]);
  return transcription::lagrangeInterpolate(lgr.support, states.middleRows(first, lgr.degree + 1),
                                            localTau(mesh, k, s))
      .transpose();
}

Eigen::VectorXd PhaseSolution::controlAt(double t) const {
  if (controls.cols() == 0) return {};
  const double s = (t - t0) / (tf - t0);
  const auto [k, first] = locate(mesh, s);
  const auto lgr = transcription::lgrPoints(mesh.degrees[k]);
  return transcription::lagrangeInterpolate(lgr.points, controls.middleRows(first, lgr.degree),
                                            localTau(mesh, k, s))
      .transpose();
}

int PhaseSolution::stateColumn(const std::string& n) const {
  return findName(state_names, n, "state", name);
}
int PhaseSolution::controlColumn(const std::string& n) const {
  return findName(control_names, n, "control", name);
}

OcpResult collectResult(transcription::Transcription& tr, const NlpSolution& solution, int worst_violations) {
  OcpResult r;
  r.nlp = solution;
  r.status = solution.status;
  r.status_text = solution.status_text;
  r.success = solution.success;
  r.iterations = solution.iterations;
  r.scaling = tr.scaling();
  r.warnings = tr.warnings();
  r.variables = tr.variableCount();
  r.constraints = tr.constraintCount();
  r.jacobian_nonzeros = static_cast<int>(tr.jacobianRows().size());
  r.hessian_nonzeros = static_cast<int>(tr.hessianRows().size());
  r.iterate = namedIterate(tr, solution);
  const Eigen::VectorXd& x = solution.x;
  const ocp::Problem& problem = tr.problem();
  r.objective = tr.objective(x.data());
  r.objective_terms = tr.objectiveTerms(x.data());
  Eigen::VectorXd g(tr.constraintCount());
  tr.constraints(x.data(), g.data());
  for (int p = 0; p < problem.phaseCount(); ++p) {
    const ocp::Phase& spec = problem.phase(p);
    PhaseSolution ph;
    ph.name = spec.name();
    ph.mesh = tr.mesh(p);
    ph.t0 = x[tr.t0Variable(p)];
    ph.tf = x[tr.tfVariable(p)];
    const int M = tr.collocationPoints(p);
    const auto& s = tr.nodeFractions(p);
    const int nx = static_cast<int>(spec.states().size()), nu = static_cast<int>(spec.controls().size());
    const int nc = static_cast<int>(spec.pathConstraints().size());
    ph.time.resize(M + 1);
    ph.states.resize(M + 1, nx);
    ph.controls.resize(M, nu);
    ph.path.resize(M, nc);
    for (int j = 0; j <= M; ++j) {
      ph.time[j] = ph.t0 + s[j] * (ph.tf - ph.t0);
      for (int i = 0; i < nx; ++i) ph.states(j, i) = x[tr.stateVariable(p, j, i)];
      if (j == M) continue;
      for (int i = 0; i < nu; ++i) ph.controls(j, i) = x[tr.controlVariable(p, j, i)];
      for (int i = 0; i < nc; ++i) ph.path(j, i) = g[tr.pathConstraint(p, j, i)];
    }
    ph.control_time = ph.time.head(M);
    for (const auto& v : spec.states()) ph.state_names.push_back(v.name);
    for (const auto& v : spec.controls()) ph.control_names.push_back(v.name);
    for (const auto& c : spec.pathConstraints()) ph.path_names.push_back(c.name);
    r.phases.push_back(std::move(ph));
  }
  for (std::size_t i = 0; i < problem.parameters().size(); ++i)
    r.parameters[problem.parameters()[i].name] = x[tr.parameterVariable(static_cast<int>(i))];

  ViolationSummary violations = worstViolations(tr, x, g, worst_violations);
  r.max_violation = violations.max_violation;
  r.worst_violations = std::move(violations.worst);
  return r;
}

OcpResult solveOcp(const ocp::Problem& problem, const std::vector<Mesh>& meshes, const ocp::Guess& guess,
                   const OcpSolveOptions& options) {
  std::ostream* progress = options.solver.progress;
  announcePhase(progress, RunPhase::Taping);
  const auto taping_started = std::chrono::steady_clock::now();
  transcription::Transcription tr(problem, meshes, guess, options.transcription);
  if (progress) {
    for (const auto& w : tr.warnings()) *progress << "warning: " << w << "\n";
    *progress << "problem: " << tr.variableCount() << " variables, " << tr.constraintCount()
              << " constraints, " << tr.jacobianRows().size() << " Jacobian and " << tr.hessianRows().size()
              << " Hessian nonzeros (taped in " << std::fixed << std::setprecision(1)
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - taping_started).count()
              << " s)" << std::defaultfloat << std::setprecision(6) << "\n";
  }
  SolverOptions solver = options.solver;
  std::string warm_start;
  if (options.warm_start) {
    if (solver.initial_point.size() > 0 || solver.dual_start)
      throw std::invalid_argument(
          "solveOcp: a warm start and solver.initial_point or solver.dual_start given together (the warm "
          "start sets both)");
    WarmStart start = warmStartFrom(tr, *options.warm_start);
    warm_start = start.describe();
    if (progress) *progress << warm_start << "\n";
    solver.initial_point = std::move(start.x);
    solver.dual_start = std::move(start.dual);
  }
  announcePhase(progress, RunPhase::Solving);
  const NlpSolution solution = solveNlp(tr, solver);
  OcpResult result = collectResult(tr, solution, options.worst_violations);
  result.warm_start = std::move(warm_start);
  return result;
}

ocp::Guess guessFromSolution(const OcpResult& result, const std::vector<Mesh>& meshes) {
  ocp::Guess guess;
  guess.parameters = result.parameters;
  for (std::size_t p = 0; p < result.phases.size(); ++p) {
    const PhaseSolution& ph = result.phases[p];
    const Mesh& mesh = meshes.empty() ? ph.mesh : meshes.size() == 1 ? meshes[0] : meshes.at(p);
    ocp::PhaseGuess pg;
    pg.t0 = ph.t0;
    pg.tf = ph.tf;
    for (double s : transcription::meshNodeFractions(mesh)) pg.time.push_back(ph.t0 + s * (ph.tf - ph.t0));
    for (const auto& n : ph.state_names) pg.columns[n].reserve(pg.time.size());
    for (const auto& n : ph.control_names) pg.columns[n].reserve(pg.time.size());
    for (double t : pg.time) {
      const Eigen::VectorXd xs = ph.stateAt(t), us = ph.controlAt(t);
      for (std::size_t i = 0; i < ph.state_names.size(); ++i) pg.columns[ph.state_names[i]].push_back(xs[i]);
      for (std::size_t i = 0; i < ph.control_names.size(); ++i)
        pg.columns[ph.control_names[i]].push_back(us[i]);
    }
    guess.phases.push_back(std::move(pg));
  }
  return guess;
}

std::string OcpResult::summary() const {
  std::ostringstream os;
  os << "status: " << status_text << (success ? "" : " (not converged)") << ", iterations " << iterations
     << ", objective " << objective << "\n";
  for (const auto& t : objective_terms) os << "  term " << t.name << " = " << t.value << "\n";
  os << "  variables " << variables << ", constraints " << constraints << ", max violation " << max_violation
     << "\n";
  for (const auto& v : worst_violations)
    os << "  violated " << v.name << " = " << v.value << " not in [" << v.lower << ", " << v.upper << "]\n";
  os << "  time " << nlp.timing.total << " s (NLP evaluation " << nlp.timing.nlp_evaluation << " s, solver "
     << nlp.timing.solver << " s), linear solver " << nlp.linear_solver << "\n";
  return os.str();
}

}  // namespace crutchgait::nlp
