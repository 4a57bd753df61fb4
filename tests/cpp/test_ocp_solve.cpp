// End-to-end solves of OCPs with analytic solutions: objective, trajectories, free final time, active
// state path constraint, static parameters, per-node data and per-node bound overrides.
#include <doctest/doctest.h>

#include "crutchgait/nlp/ocp_solver.hpp"
#include "crutchgait/ocp/test_problems.hpp"

using namespace crutchgait;

namespace {

nlp::OcpResult solveTest(
    const ocp::TestProblem& t, int intervals, int degree,
    transcription::CollocationForm form = transcription::CollocationForm::Differentiation) {
  nlp::OcpSolveOptions options;
  options.transcription.form = form;
  options.solver.ipopt.set("tol", 1e-10);
  return nlp::solveOcp(t.problem, {transcription::Mesh::uniform(intervals, degree)}, t.guess, options);
}

ocp::AnalyticError errorOf(const ocp::TestProblem& t, const nlp::OcpResult& r) {
  const auto& ph = r.phases[0];
  return ocp::analyticError(t, ph.time, ph.states, ph.control_time, ph.controls, r.objective, ph.tf);
}

}  // namespace

TEST_CASE("minimum-energy double integrator is solved exactly (cubic state)") {
  const auto t = ocp::makeTestProblem("min_energy");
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
