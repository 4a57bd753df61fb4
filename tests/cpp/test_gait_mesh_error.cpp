// The gait model as an ODE (physical_dynamics.hpp) against the collocation: at every collocation point of a
// converged solve its forward-dynamics accelerations equal the solution's (inverse dynamics = actuators
// there), and between them the integrated motion departs from the polynomials by the mesh error, which
// falls when the mesh is refined.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "crutchgait/gait/physical_dynamics.hpp"
#include "crutchgait/gait/solve.hpp"
#include "crutchgait/run/config_file.hpp"

using namespace crutchgait;

namespace {

struct Solved {
  std::unique_ptr<gait::GaitProblem> problem;
  nlp::OcpResult result;
};

Solved solve(int intervals) {
  const auto config =
      run::parseConfigToml("[mesh]\nintervals = " + std::to_string(intervals) + "\n", "t.toml");
  Solved s{gait::buildGaitProblem(config), {}};
  nlp::OcpSolveOptions options;
  options.transcription.scaling = s.problem->scaling;
  options.solver.ipopt = gait::ipoptOptionsFor(config);
  s.result = nlp::solveOcp(s.problem->ocp, {s.problem->mesh}, s.problem->guess, options);
  REQUIRE(s.result.success);
  return s;
}

}  // namespace

TEST_CASE("forward dynamics at the collocation points reproduce the solution's accelerations") {
  const Solved s = solve(30);
  const gait::GaitProblem& g = *s.problem;
  const nlp::PhaseSolution& phase = s.result.phases[0];
  const auto dynamics =
      gait::physicalDynamics(g, phase.states.row(0).transpose(), phase.controls.row(0).transpose());
  double worst = 0.0;
  Eigen::VectorXd xdot(g.layout.states);
  for (int j = 0; j < phase.controls.rows(); ++j) {
    dynamics(phase.time[j], phase.states.row(j).transpose(), phase.controls.row(j).transpose(), xdot);
    for (int i = 0; i < g.layout.nq; ++i) {
      const int accel = phase.controlColumn(g.model->coordinates()[i].name + "_accel");
      worst = std::max(worst, std::abs(xdot[g.layout.qd + i] - phase.controls(j, accel)));
    }
  }
  CHECK(worst < 1e-3);  // rad/s^2 (m/s^2): the dynamics constraints hold to Ipopt's tolerance

  const auto errors = gait::meshErrors(g, s.result);
  REQUIRE(errors.size() == 30);
  for (const auto& e : errors) CHECK_MESSAGE(e.failure.empty(), e.failure);
  // The mesh is too coarse where contacts begin and end: the worst interval touches a schedule edge.
  const auto worst_interval =
      *std::max_element(errors.begin(), errors.end(),
                        [](const auto& a, const auto& b) { return a.relative_error < b.relative_error; });
  bool at_edge = false;
  for (double edge : g.schedule.edges(g.pattern->meshWindows()))
    for (double t : {worst_interval.t_start, worst_interval.t_end})
      at_edge = at_edge || std::abs(t / g.duration - edge) < 1e-9;
  CHECK_MESSAGE(at_edge, "worst interval ", worst_interval.interval, " at ", worst_interval.t_start, " s");
  MESSAGE("30 intervals: max relative error " << nlp::maxRelativeError(errors));
  CHECK(nlp::maxRelativeError(errors) > 1e-6);  // a coarse mesh is not exact
}
