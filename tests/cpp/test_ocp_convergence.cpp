// Convergence of the LGR transcription: the state error falls like h^(N+1) under h-refinement (N = 3) and
// exponentially under p-refinement, for a linear-quadratic problem and the nonlinear free-time
// brachistochrone.
#include <doctest/doctest.h>

#include <cmath>

#include "crutchgait/nlp/ocp_solver.hpp"
#include "crutchgait/testing/test_problems.hpp"

using namespace crutchgait;

namespace {

testing::AnalyticError errorAt(const testing::TestProblem& t, int intervals, int degree) {
  nlp::OcpSolveOptions options;
  options.solver.ipopt.set("tol", 1e-12).set("bound_relax_factor", 0.0);
  const auto r =
      nlp::solveOcp(t.problem, {transcription::Mesh::uniform(intervals, degree)}, t.guess, options);
  REQUIRE(r.success);
  const auto& ph = r.phases[0];
  return testing::analyticError(t, ph.time, ph.states, ph.control_time, ph.controls, r.objective, ph.tf);
}

}  // namespace

TEST_CASE("h-refinement with degree 3: state error of order h^4") {
  for (const char* name : {"lqr", "brachistochrone"}) {
    CAPTURE(name);
    const auto t = testing::makeTestProblem(name);
    const double e4 = errorAt(t, 4, 3).states, e8 = errorAt(t, 8, 3).states, e16 = errorAt(t, 16, 3).states;
    const double rate1 = std::log2(e4 / e8), rate2 = std::log2(e8 / e16);
    CHECK(rate1 > 3.5);
    CHECK(rate1 < 4.5);
    CHECK(rate2 > 3.5);
    CHECK(rate2 < 4.5);
  }
}

TEST_CASE("p-refinement on one interval: exponential convergence") {
  const auto t = testing::makeTestProblem("lqr");
  double previous = errorAt(t, 1, 2).states;
  for (int degree : {4, 6, 8}) {
    const double e = errorAt(t, 1, degree).states;
    CAPTURE(degree);
    CHECK(e < previous / 50.0);  // each +2 in degree gains well over an order of magnitude
    previous = e;
  }
  CHECK(previous < 1e-8);
  // The objective converges faster still (Radau quadrature is exact to degree 2N - 2).
  CHECK(errorAt(t, 1, 8).objective < 1e-12);
}
