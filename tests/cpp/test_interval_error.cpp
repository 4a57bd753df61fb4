// The integrator against closed-form solutions, and the per-interval error estimate against the analytic
// test problems: it falls at the collocation's order under h-refinement and points at a broken interval.
#include <doctest/doctest.h>

#include <cmath>

#include "crutchgait/nlp/interval_error.hpp"
#include "crutchgait/nlp/mesh_refinement.hpp"
#include "crutchgait/nlp/ocp_solver.hpp"
#include "crutchgait/numerics/dormand_prince.hpp"
#include "crutchgait/testing/test_problems.hpp"

using namespace crutchgait;

TEST_CASE("Dormand-Prince integrates the harmonic oscillator and a forced decay to the tolerance") {
  const numerics::OdeFunction oscillator = [](double, const Eigen::VectorXd& y, Eigen::VectorXd& d) {
    d << y[1], -4.0 * y[0];
  };
  numerics::OdeStatistics stats;
  const std::vector<double> outputs = {0.5, 1.0, 3.0, 3.0, 10.0};
  const Eigen::MatrixXd y =
      numerics::integrate(oscillator, 0.0, Eigen::Vector2d(1.0, 0.0), outputs, {}, stats);
  REQUIRE(stats.completed());
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    CAPTURE(outputs[i]);
    CHECK(std::abs(y(0, static_cast<int>(i)) - std::cos(2.0 * outputs[i])) < 1e-7);
    CHECK(std::abs(y(1, static_cast<int>(i)) + 2.0 * std::sin(2.0 * outputs[i])) < 1e-7);
  }
  // y' = -50 (y - sin t): a fast decay onto a slow forcing (mildly stiff); closed form below.
  const numerics::OdeFunction decay = [](double t, const Eigen::VectorXd& y, Eigen::VectorXd& d) {
    d[0] = -50.0 * (y[0] - std::sin(t));
  };
  const auto exact = [](double t) {
    const double a = 50.0 / 2501.0;
    return 50.0 * a * std::sin(t) - a * std::cos(t) + (1.0 + a) * std::exp(-50.0 * t);
  };
  const Eigen::MatrixXd z = numerics::integrate(decay, 0.0, Eigen::VectorXd::Ones(1), {0.1, 2.0}, {}, stats);
  CHECK(std::abs(z(0, 0) - exact(0.1)) < 1e-8);
  CHECK(std::abs(z(0, 1) - exact(2.0)) < 1e-8);
}

TEST_CASE("the integrator reports a non-finite derivative and a step limit instead of returning garbage") {
  const numerics::OdeFunction blowup = [](double, const Eigen::VectorXd& y, Eigen::VectorXd& d) {
    d[0] = y[0] * y[0];  // y = 1 / (1 - t): infinite at t = 1
  };
  numerics::OdeStatistics stats;
  numerics::OdeOptions few;
  few.max_steps = 50;
  const Eigen::MatrixXd y =
      numerics::integrate(blowup, 0.0, Eigen::VectorXd::Ones(1), {0.5, 2.0}, few, stats);
  CHECK(std::abs(y(0, 0) - 2.0) < 1e-7);
  CHECK(std::isnan(y(0, 1)));
  CHECK_FALSE(stats.completed());
  CHECK(stats.failure.find("step limit") != std::string::npos);
}

namespace {

nlp::OcpResult solved(const testing::TestProblem& t, int intervals, int degree) {
  nlp::OcpSolveOptions options;
  options.solver.ipopt.set("tol", 1e-12).set("bound_relax_factor", 0.0);
  auto r = nlp::solveOcp(t.problem, {transcription::Mesh::uniform(intervals, degree)}, t.guess, options);
  REQUIRE(r.success);
  return r;
}

double estimate(const testing::TestProblem& t, int intervals, int degree) {
  const nlp::OcpResult r = solved(t, intervals, degree);
  const auto errors = nlp::intervalErrors(r.phases[0], nlp::phaseDynamics(t.problem, r, 0));
  REQUIRE(static_cast<int>(errors.size()) == intervals);
  for (const auto& e : errors) REQUIRE(e.failure.empty());
  return nlp::maxRelativeError(errors);
}

}  // namespace

TEST_CASE("the interval error estimate falls like h^(N+1) on the nonlinear brachistochrone") {
  const auto t = testing::makeTestProblem("brachistochrone");
  const double e4 = estimate(t, 4, 3), e8 = estimate(t, 8, 3), e16 = estimate(t, 16, 3);
  CAPTURE(e4);
  CAPTURE(e8);
  CAPTURE(e16);
  CHECK(std::log2(e4 / e8) > 3.0);
  CHECK(std::log2(e8 / e16) > 3.0);
  CHECK(e16 < 1e-5);
}

TEST_CASE("dynamics linear in the state and the control polynomial are integrated exactly") {
  // x' = v, v' = u with u the interval's control polynomial: the collocation polynomial is the exact
  // solution, so the estimate is round-off whatever the mesh (its error is in the control, not the dynamics).
  const auto t = testing::makeTestProblem("lqr");
  CHECK(estimate(t, 4, 3) < 1e-12);
}

TEST_CASE("a perturbed node shows up in its interval, named by its state") {
  const auto t = testing::makeTestProblem("lqr");
  nlp::OcpResult r = solved(t, 6, 3);
  const auto dynamics = nlp::phaseDynamics(t.problem, r, 0);
  const double clean = nlp::maxRelativeError(nlp::intervalErrors(r.phases[0], dynamics));
  nlp::PhaseSolution& phase = r.phases[0];
  phase.states(3 * 3 + 2, 0) += 1e-3;  // a node inside interval 3
  const auto errors = nlp::intervalErrors(phase, dynamics);
  int worst = 0;
  for (int k = 1; k < 6; ++k)
    if (errors[k].relative_error > errors[worst].relative_error) worst = k;
  CHECK(worst == 3);
  CHECK(errors[3].relative_error > 100 * clean);
  CHECK(errors[3].worst_state == phase.state_names[0]);
  CHECK(errors[3].absolute_error == doctest::Approx(1e-3).epsilon(0.05));
}

TEST_CASE("h refinement splits the intervals above the tolerance and keeps every break") {
  const transcription::Mesh mesh = transcription::Mesh::fromBreaks({0.0, 0.25, 0.5, 1.0}, 3);
  std::vector<nlp::IntervalError> errors(3);
  errors[0].relative_error = 1e-6;  // kept
  errors[1].relative_error = 2e-3;  // (2)^(1/4) -> at least 2 parts
  errors[2].relative_error = 1.0;   // (1000)^(1/4) = 5.6 -> capped at 4
  nlp::MeshRefinementOptions options;
  const transcription::Mesh refined = nlp::refinedMesh(mesh, errors, options);
  CHECK(refined.breaks == std::vector<double>{0.0, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875, 1.0});
  CHECK(refined.degrees == std::vector<int>(7, 3));
}

TEST_CASE("refinement of the brachistochrone meets its tolerance and the error falls pass by pass") {
  const auto t = testing::makeTestProblem("brachistochrone");
  const nlp::OcpResult first = solved(t, 3, 3);
  nlp::OcpSolveOptions solve;
  solve.solver.ipopt.set("tol", 1e-12).set("bound_relax_factor", 0.0);
  nlp::MeshRefinementOptions options;
  options.tolerance = 1e-6;
  options.max_passes = 6;
  const auto dynamics = [&t](const nlp::OcpResult& r) { return nlp::phaseDynamics(t.problem, r, 0); };
  const nlp::RefinedSolution refined = nlp::refineSolution(t.problem, first, dynamics, solve, options);
  INFO(refined.stop_reason);
  REQUIRE(refined.converged());
  REQUIRE(refined.passes.size() >= 2);
  for (size_t k = 1; k < refined.passes.size(); ++k) {
    CHECK(refined.passes[k].intervals > refined.passes[k - 1].intervals);
    CHECK(refined.passes[k].max_error < refined.passes[k - 1].max_error);
  }
  CHECK(nlp::maxRelativeError(refined.errors) <= 1e-6);
  // The refined solution is closer to the analytic one than the first.
  const auto error_of = [&t](const nlp::OcpResult& r) {
    const auto& ph = r.phases[0];
    return testing::analyticError(t, ph.time, ph.states, ph.control_time, ph.controls, r.objective, ph.tf)
        .states;
  };
  CHECK(error_of(refined.result) < error_of(first) / 10.0);
}
