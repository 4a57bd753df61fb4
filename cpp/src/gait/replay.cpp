#include "crutchgait/gait/replay.hpp"

#include <cmath>
#include <limits>

#include "crutchgait/gait/physical_dynamics.hpp"

namespace crutchgait::gait {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

CycleReplay replayCycle(const GaitProblem& g, const nlp::OcpResult& result) {
  const nlp::PhaseSolution& phase = result.phases.at(0);
  const int nq = g.layout.nq, nodes = static_cast<int>(phase.time.size());
  CycleReplay r;
  r.time = phase.time;
  for (const auto& c : g.model->coordinates()) r.coordinates.push_back(c.name);
  r.q = r.qd = Eigen::MatrixXd::Constant(nodes, nq, kNaN);
  r.q_solution = phase.states.middleCols(g.layout.q, nq);
  const auto dynamics =
      physicalDynamics(g, phase.states.row(0).transpose(), phase.controls.row(0).transpose());
  r.intervals = nlp::intervalErrors(phase, dynamics, meshErrorOptions(g));
  Eigen::VectorXd x = phase.states.row(0).transpose();
  r.q.row(0) = x.segment(g.layout.q, nq).transpose();
  r.qd.row(0) = x.segment(g.layout.qd, nq).transpose();
  numerics::OdeOptions options;
  for (int k = 0, node = 0; k < phase.mesh.intervals() && r.failure.empty();
       node += phase.mesh.degrees[k], ++k) {
    numerics::OdeStatistics stats;
    const Eigen::MatrixXd y = nlp::integrateInterval(phase, k, x, dynamics, options, stats);
    r.integrator_steps += stats.steps;
    r.failure = stats.failure;
    for (int j = 1; j <= phase.mesh.degrees[k]; ++j) {
      r.q.row(node + j) = y.col(j - 1).segment(g.layout.q, nq).transpose();
      r.qd.row(node + j) = y.col(j - 1).segment(g.layout.qd, nq).transpose();
    }
    x = y.col(phase.mesh.degrees[k] - 1);
  }
  const Eigen::MatrixXd deviation = (r.q - r.q_solution).cwiseAbs();
  r.drift.resize(nq);
  r.departure_time = Eigen::VectorXd::Constant(nq, kNaN);
  for (int i = 0; i < nq; ++i) {
    const bool rotation = g.model->coordinates()[i].type == multibody::MotionType::Rotation;
    const double threshold = rotation ? M_PI / 180.0 : 0.01;
    r.drift[i] = 0.0;
    for (int j = 0; j < nodes; ++j) {
      const double d = deviation(j, i);  // NaN past a failure: the drift is that of the part integrated
      if (!std::isfinite(d)) continue;
      r.drift[i] = std::max(r.drift[i], d);
      if (d > threshold && std::isnan(r.departure_time[i])) r.departure_time[i] = r.time[j];
    }
  }
  return r;
}

}  // namespace crutchgait::gait
