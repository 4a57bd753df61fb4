#include "crutchgait/nlp/interval_error.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "crutchgait/ocp/node_evaluation.hpp"
#include "crutchgait/transcription/lgr.hpp"
#include "crutchgait/transcription/value_tape.hpp"

namespace crutchgait::nlp {

namespace {

int firstNode(const transcription::Mesh& mesh, int interval) {
  int first = 0;
  for (int k = 0; k < interval; ++k) first += mesh.degrees[k];
  return first;
}

IntervalError compare(const PhaseSolution& phase, int k, const Eigen::MatrixXd& integrated,
                      const std::vector<int>& states, const Eigen::VectorXd& magnitude) {
  const int first = firstNode(phase.mesh, k), degree = phase.mesh.degrees[k];
  IntervalError e;
  e.interval = k;
  e.t_start = phase.time[first];
  e.t_end = phase.time[first + degree];
  e.degree = degree;
  for (int j = 1; j <= degree; ++j)
    for (int i : states) {
      const double difference = std::abs(integrated(i, j - 1) - phase.states(first + j, i));
      const double relative =
          std::isfinite(difference) ? difference / magnitude[i] : std::numeric_limits<double>::infinity();
      if (relative > e.relative_error || e.worst_state.empty()) {
        e.relative_error = relative;
        e.absolute_error = difference;
        e.worst_state = phase.state_names[i];
      }
    }
  return e;
}

}  // namespace

Eigen::MatrixXd integrateInterval(const PhaseSolution& phase, int k, const Eigen::VectorXd& start,
                                  const StateDerivative& dynamics, const numerics::OdeOptions& options,
                                  numerics::OdeStatistics& statistics) {
  const int first = firstNode(phase.mesh, k), degree = phase.mesh.degrees[k];
  const transcription::LgrPoints lgr = transcription::lgrPoints(degree);
  const Eigen::MatrixXd controls = phase.controls.middleRows(first, degree);
  const double t_start = phase.time[first], t_end = phase.time[first + degree];
  Eigen::VectorXd u;
  const numerics::OdeFunction f = [&](double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) {
    const double tau = 2.0 * (t - t_start) / (t_end - t_start) - 1.0;
    if (controls.cols() > 0) u = transcription::lagrangeInterpolate(lgr.points, controls, tau).transpose();
    dynamics(t, x, u, xdot);
  };
  std::vector<double> outputs;
  for (int j = 1; j <= degree; ++j) outputs.push_back(phase.time[first + j]);
  return numerics::integrate(f, t_start, start, outputs, options, statistics);
}

std::vector<IntervalError> intervalErrors(const PhaseSolution& phase, const StateDerivative& dynamics,
                                          const IntervalErrorOptions& options) {
  const int nx = static_cast<int>(phase.states.cols());
  std::vector<int> states = options.states;
  if (states.empty())
    for (int i = 0; i < nx; ++i) states.push_back(i);
  const Eigen::VectorXd magnitude = 1.0 + phase.states.cwiseAbs().colwise().maxCoeff().transpose().array();
  std::vector<IntervalError> errors;
  for (int k = 0, first = 0; k < phase.mesh.intervals(); first += phase.mesh.degrees[k], ++k) {
    numerics::OdeStatistics statistics;
    const Eigen::MatrixXd integrated = integrateInterval(phase, k, phase.states.row(first).transpose(),
                                                         dynamics, options.integrator, statistics);
    IntervalError e = compare(phase, k, integrated, states, magnitude);
    e.integrator_steps = statistics.steps;
    e.failure = statistics.failure;
    if (!e.failure.empty()) e.relative_error = std::numeric_limits<double>::infinity();
    errors.push_back(std::move(e));
  }
  return errors;
}

double maxRelativeError(const std::vector<IntervalError>& errors) {
  double worst = 0.0;
  for (const IntervalError& e : errors) worst = std::max(worst, e.relative_error);
  return worst;
}

StateDerivative phaseDynamics(const ocp::Problem& problem, const OcpResult& result, int phase_index) {
  const ocp::Phase& phase = problem.phase(phase_index);
  if (!phase.dataNames().empty())
    throw std::invalid_argument("phaseDynamics: phase '" + phase.name() +
                                "' has per-node data; give its dynamics as a StateDerivative");
  const PhaseSolution& solution = result.phases.at(phase_index);
  const int nx = static_cast<int>(phase.states().size()), nu = static_cast<int>(phase.controls().size());
  Eigen::VectorXd parameters(static_cast<int>(problem.parameters().size()));
  for (int i = 0; i < parameters.size(); ++i)
    parameters[i] = result.parameters.at(problem.parameters()[i].name);
  const auto record = [&phase, nx, nu, parameters, t0 = solution.t0, tf = solution.tf](
                          const transcription::ValueTape::ADVector& z,
                          transcription::ValueTape::ADVector& y) {
    ocp::NodeInput<ADScalar> in;
    in.x = z.segment(0, nx);
    in.u = z.segment(nx, nu);
    in.t = z[nx + nu];
    in.p = parameters.cast<ADScalar>();
    in.t0 = t0;
    in.tf = tf;
    y = ocp::evaluateNodeFunctions(phase, in).dynamics;
  };
  Eigen::VectorXd z(nx + nu + 1);
  z << solution.states.row(0).transpose(),
      nu > 0 ? Eigen::VectorXd(solution.controls.row(0).transpose()) : Eigen::VectorXd(), solution.t0;
  auto tape = std::make_shared<transcription::ValueTape>(record, z);
  return [tape, nx, nu](double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& xdot) {
    Eigen::VectorXd input(nx + nu + 1);
    input << x, u, t;
    tape->evaluate(input, xdot);
  };
}

}  // namespace crutchgait::nlp
