#include "crutchgait/nlp/interval_error.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "crutchgait/transcription/lgr.hpp"
#include "crutchgait/transcription/value_tape.hpp"

namespace crutchgait::nlp {

namespace {

struct Interval {
  int index, first_node, degree;
  double t_start, t_end;
  transcription::LgrPoints lgr;
  double timeAt(double tau) const { return t_start + 0.5 * (tau + 1.0) * (t_end - t_start); }
  double tauAt(double t) const { return 2.0 * (t - t_start) / (t_end - t_start) - 1.0; }
};

IntervalError compare(const Interval& k, const PhaseSolution& phase, const Eigen::MatrixXd& integrated,
                      const std::vector<int>& states, const Eigen::VectorXd& magnitude) {
  IntervalError e;
  e.interval = k.index;
  e.t_start = k.t_start;
  e.t_end = k.t_end;
  e.degree = k.degree;
  for (int j = 1; j <= k.degree; ++j)
    for (int i : states) {
      const double difference = std::abs(integrated(i, j - 1) - phase.states(k.first_node + j, i));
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

IntervalError integrateInterval(const Interval& k, const PhaseSolution& phase,
                                const StateDerivative& dynamics, const IntervalErrorOptions& options,
                                const std::vector<int>& states, const Eigen::VectorXd& magnitude) {
  const Eigen::MatrixXd controls = phase.controls.middleRows(k.first_node, k.degree);
  Eigen::VectorXd u;
  const numerics::OdeFunction f = [&](double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) {
    u = controls.cols() == 0
            ? Eigen::VectorXd()
            : Eigen::VectorXd(
                  transcription::lagrangeInterpolate(k.lgr.points, controls, k.tauAt(t)).transpose());
    dynamics(t, x, u, xdot);
  };
  std::vector<double> outputs;
  for (int j = 1; j <= k.degree; ++j) outputs.push_back(k.timeAt(k.lgr.support[j]));
  numerics::OdeStatistics statistics;
  const Eigen::VectorXd start = phase.states.row(k.first_node).transpose();
  const Eigen::MatrixXd integrated =
      numerics::integrate(f, k.t_start, start, outputs, options.integrator, statistics);
  IntervalError e = compare(k, phase, integrated, states, magnitude);
  e.integrator_steps = statistics.steps;
  e.failure = statistics.failure;
  if (!e.failure.empty()) e.relative_error = std::numeric_limits<double>::infinity();
  return e;
}

}  // namespace

std::vector<IntervalError> intervalErrors(const PhaseSolution& phase, const StateDerivative& dynamics,
                                          const IntervalErrorOptions& options) {
  const int nx = static_cast<int>(phase.states.cols());
  std::vector<int> states = options.states;
  if (states.empty())
    for (int i = 0; i < nx; ++i) states.push_back(i);
  const Eigen::VectorXd magnitude = 1.0 + phase.states.cwiseAbs().colwise().maxCoeff().transpose().array();
  std::vector<IntervalError> errors;
  const double span = phase.tf - phase.t0;
  for (int k = 0, first = 0; k < phase.mesh.intervals(); first += phase.mesh.degrees[k], ++k) {
    const int degree = phase.mesh.degrees[k];
    const Interval interval{k,
                            first,
                            degree,
                            phase.t0 + span * phase.mesh.breaks[k],
                            phase.t0 + span * phase.mesh.breaks[k + 1],
                            transcription::lgrPoints(degree)};
    errors.push_back(integrateInterval(interval, phase, dynamics, options, states, magnitude));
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
    ocp::NodeOutput<ADScalar> out;
    out.dynamics = ocp::Vector<ADScalar>::Constant(nx, ocp::Phase::nan());
    out.path =
        ocp::Vector<ADScalar>::Constant(static_cast<int>(phase.pathConstraints().size()), ocp::Phase::nan());
    out.integrands =
        ocp::Vector<ADScalar>::Constant(static_cast<int>(phase.integrals().size()), ocp::Phase::nan());
    for (const ocp::NodeFunctionAD& f : phase.nodeFunctions()) f(in, out);
    y = out.dynamics;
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
