// End-to-end solves of OCPs with analytic solutions: objective, trajectories, free final time, active
// state path constraint, static parameters, per-node data and per-node bound overrides.
#include <doctest/doctest.h>

#include "crutchgait/nlp/ocp_solver.hpp"
#include "crutchgait/testing/test_problems.hpp"

using namespace crutchgait;

namespace {

nlp::OcpResult solveTest(
    const testing::TestProblem& t, int intervals, int degree,
    transcription::CollocationForm form = transcription::CollocationForm::Differentiation) {
  nlp::OcpSolveOptions options;
  options.transcription.form = form;
  options.solver.ipopt.set("tol", 1e-10);
  // Ipopt relaxes bounds by 1e-8 by default, which moves an active constraint's optimum by ~1e-7: switch it
  // off so that the tests see the discretization error alone.
  options.solver.ipopt.set("bound_relax_factor", 0.0);
  return nlp::solveOcp(t.problem, {transcription::Mesh::uniform(intervals, degree)}, t.guess, options);
}

testing::AnalyticError errorOf(const testing::TestProblem& t, const nlp::OcpResult& r) {
  const auto& ph = r.phases[0];
  return testing::analyticError(t, ph.time, ph.states, ph.control_time, ph.controls, r.objective, ph.tf);
}

}  // namespace

TEST_CASE("minimum-energy double integrator is solved exactly (cubic state)") {
  const auto t = testing::makeTestProblem("min_energy");
  const auto r = solveTest(t, 4, 3);
  REQUIRE(r.success);
  CHECK(r.status_text == "optimal");
  const auto e = errorOf(t, r);
  CHECK(e.objective < 1e-8);
  CHECK(e.states < 1e-8);
  CHECK(e.controls < 1e-7);
  REQUIRE(r.objective_terms.size() == 1);
  CHECK(r.objective_terms[0].name == "effort");
  CHECK(r.objective_terms[0].value == doctest::Approx(6.0).epsilon(1e-9));
  CHECK(r.max_violation < 1e-8);
}

TEST_CASE("scalar LQR matches cosh/sinh solution in both collocation forms") {
  const auto t = testing::makeTestProblem("lqr");
  for (auto form :
       {transcription::CollocationForm::Differentiation, transcription::CollocationForm::Integration}) {
    const auto r = solveTest(t, 8, 5, form);
    REQUIRE(r.success);
    const auto e = errorOf(t, r);
    CHECK(e.objective < 1e-8);
    CHECK(e.states < 1e-7);
    CHECK(e.controls < 1e-6);
    double sum = 0;
    for (const auto& term : r.objective_terms) sum += term.value;
    CHECK(sum == doctest::Approx(r.objective).epsilon(1e-12));
    REQUIRE(r.objective_terms.size() == 2);
    CHECK(r.objective_terms[0].name == "state");
    CHECK(r.objective_terms[1].name == "effort");
  }
}

TEST_CASE("static parameter with boundary constraint and Mayer term") {
  const auto t = testing::makeTestProblem("lqr_parameter");
  const auto r = solveTest(t, 8, 4);
  REQUIRE(r.success);
  CHECK(r.parameters.at("p") == doctest::Approx(t.parameters.at("p")).epsilon(1e-7));
  CHECK(errorOf(t, r).objective < 1e-8);
  CHECK(errorOf(t, r).states < 1e-7);
  REQUIRE(r.objective_terms.size() == 3);
  CHECK(r.objective_terms[2].name == "parameter_cost");
  const double p = r.parameters.at("p");
  CHECK(r.objective_terms[2].value == doctest::Approx(0.5 * p * p).epsilon(1e-12));
}

TEST_CASE("Bryson-Denham: the state path constraint becomes active on [1/3, 2/3]") {
  const auto t = testing::makeTestProblem("bryson_denham");
  const auto r = solveTest(t, 9, 4);  // breaks at 1/3 and 2/3 align with the junctions
  REQUIRE(r.success);
  const auto e = errorOf(t, r);
  // The multiplier of x <= 1/9 vanishes inside the boundary arc (a second-order state constraint), so the
  // interior point method leaves x a little below the bound there: trajectories agree to ~1e-6, not 1e-10.
  CHECK(e.objective < 1e-7);
  CHECK(e.states < 1e-5);
  CHECK(e.controls < 1e-4);
  const auto& ph = r.phases[0];
  int active = 0;
  for (int j = 0; j < ph.control_time.size(); ++j)
    if (ph.control_time[j] > 0.34 && ph.control_time[j] < 0.66) {
      CHECK(ph.path(j, 0) <= 1.0 / 9.0);
      CHECK(ph.path(j, 0) > 1.0 / 9.0 - 1e-5);  // unconstrained, x would reach 1/4
      ++active;
    }
  CHECK(active > 5);
  CHECK(ph.path_names[0] == "x_max");
}

TEST_CASE("brachistochrone: free final time converges to the cycloid") {
  const auto t = testing::makeTestProblem("brachistochrone");
  const auto r = solveTest(t, 10, 5);
  REQUIRE(r.success);
  const auto e = errorOf(t, r);
  CHECK(e.final_time < 1e-7);
  CHECK(e.states < 1e-6);
  CHECK(e.controls < 1e-4);
  CHECK(r.phases[0].tf == doctest::Approx(t.final_time).epsilon(1e-7));
}

TEST_CASE("per-node data enters the tape as dynamic parameters") {
  const auto t = testing::makeTestProblem("data_gain");
  const auto r = solveTest(t, 4, 5);
  REQUIRE(r.success);
  const auto e = errorOf(t, r);
  CHECK(e.objective < 1e-8);
  CHECK(e.states < 1e-7);
}

TEST_CASE("per-node overrides of path-constraint and control bounds") {
  for (const char* name : {"swing_path", "swing_control"}) {
    CAPTURE(name);
    const auto t = testing::makeTestProblem(name);
    const auto r = solveTest(t, 6, 3);
    REQUIRE(r.success);
    const auto e = errorOf(t, r);
    CHECK(e.objective < 1e-6);
    CHECK(e.states < 1e-7);
    const auto& ph = r.phases[0];
    for (int j = 0; j < ph.control_time.size(); ++j)
      if (ph.control_time[j] >= 0.5) CHECK(std::fabs(ph.controls(j, 0)) < 1e-9);
  }
}

TEST_CASE("implicit dynamics (state derivatives as controls + residual constraints) give the same solution") {
  const auto t = testing::makeTestProblem("brachistochrone");
  ocp::Problem implicit;
  ocp::Phase& ph = implicit.addPhase("main");
  ph.setFinalTime({0.1, 10.0});
  ph.addState("x", {0, 10}, ocp::Bounds::fixed(0), ocp::Bounds::fixed(2));
  ph.addState("y", {0, 10}, ocp::Bounds::fixed(0), ocp::Bounds::fixed(1));
  ph.addState("v", {0, 20}, ocp::Bounds::fixed(0));
  ph.addControl("theta", {0, M_PI});
  ph.setImplicitDynamics({"rx", "ry", "rv"}, [](const auto& in, const auto& xdot, auto& r) {
    using std::cos;
    using std::sin;
    r[0] = xdot[0] - in.x[2] * sin(in.u[0]);
    r[1] = xdot[1] - in.x[2] * cos(in.u[0]);
    r[2] = xdot[2] - 9.81 * cos(in.u[0]);
  });
  implicit.addMayer("time", [](const auto& e) { return e.phase(0).tf; });
  CHECK(ph.controls().size() == 4);
  CHECK(ph.controls()[1].name == "der(x)");
  const auto a = solveTest(t, 8, 4);
  testing::TestProblem ti = t;
  ti.problem = implicit;
  const auto b = solveTest(ti, 8, 4);
  REQUIRE(a.success);
  REQUIRE(b.success);
  CHECK(b.objective == doctest::Approx(a.objective).epsilon(1e-9));
  CHECK((b.phases[0].states - a.phases[0].states).cwiseAbs().maxCoeff() < 1e-7);
}

TEST_CASE("two linked phases with a free junction time solve the one-phase problem") {
  ocp::Problem problem;
  for (int k = 0; k < 2; ++k) {
    ocp::Phase& ph = problem.addPhase(k == 0 ? "first" : "second");
    ph.addState("x", {-10, 10}, k == 0 ? std::optional(ocp::Bounds::fixed(0)) : std::nullopt,
                k == 1 ? std::optional(ocp::Bounds::fixed(1)) : std::nullopt);
    ph.addState("v", {-10, 10}, k == 0 ? std::optional(ocp::Bounds::fixed(0)) : std::nullopt,
                k == 1 ? std::optional(ocp::Bounds::fixed(0)) : std::nullopt);
    ph.addControl("u", {-50, 50});
    ph.setInitialTime(k == 0 ? ocp::Bounds::fixed(0) : ocp::Bounds{0.2, 0.8});
    ph.setFinalTime(k == 0 ? ocp::Bounds{0.2, 0.8} : ocp::Bounds::fixed(1));
    ph.setDynamics([](const auto& in, auto& xdot) {
      xdot[0] = in.x[1];
      xdot[1] = in.u[0];
    });
    ph.addIntegral("effort", [](const auto& in) { return 0.5 * in.u[0] * in.u[0]; });
  }
  problem.addLinkage(0, 1);
  nlp::OcpSolveOptions options;
  options.solver.ipopt.set("tol", 1e-10);
  const auto r = nlp::solveOcp(problem, {transcription::Mesh::uniform(3, 4)}, {}, options);
  REQUIRE(r.success);
  CHECK(r.objective == doctest::Approx(6.0).epsilon(1e-7));
  REQUIRE(r.objective_terms.size() == 2);
  CHECK(r.objective_terms[0].name == "first.effort");
  CHECK(r.phases[0].tf == doctest::Approx(r.phases[1].t0).epsilon(1e-10));
  const auto t = testing::makeTestProblem("min_energy");
  for (const auto& ph : r.phases)
    for (int j = 0; j < ph.time.size(); ++j)
      CHECK((ph.states.row(j).transpose() - t.states(ph.time[j])).cwiseAbs().maxCoeff() < 1e-6);
}

TEST_CASE("a deadline that has passed stops the solve at its next iteration with its own status") {
  const auto t = testing::makeTestProblem("brachistochrone");
  nlp::OcpSolveOptions options;
  options.solver.deadline = std::chrono::steady_clock::now();
  const auto r = nlp::solveOcp(t.problem, {transcription::Mesh::uniform(10, 4)}, t.guess, options);
  CHECK(r.status == nlp::SolveStatus::MaximumWallTime);
  CHECK(r.status_text == "wall-time limit reached");
  CHECK(r.nlp.stop_reason == "wall-time limit");
  CHECK_FALSE(r.success);
  CHECK(r.iterations == 0);
  CHECK(r.phases.size() == 1);  // the result holds the iterate it stopped at
}
