// The rough edges of defining a problem with the public ocp API: writes past the end of a node or endpoint
// function's outputs are errors naming the function, the index and the size (never heap corruption), and
// definitions that solve without meaning what they say (an unset final time, no objective, an unbounded
// control, an extra guess phase) are warned about.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "crutchgait/nlp/ocp_solver.hpp"
#include "crutchgait/testing/test_problems.hpp"

using namespace crutchgait;
using ocp::Bounds;
using transcription::Mesh;
using transcription::Transcription;

namespace {

/// x' = v, v' = u, rest to rest in unit time with minimum effort: well posed, no warnings (the
/// verification suite's min_energy problem).
ocp::Problem restToRest() {
  return testing::makeTestProblem("min_energy").problem;
}

std::string tapingError(const ocp::Problem& p) {
  try {
    Transcription tr(p, {Mesh::uniform(2, 3)});
  } catch (const ocp::ProblemError& e) {
    return e.what();
  }
  return "";
}

bool warns(const Transcription& tr, const std::string& text) {
  const auto& w = tr.warnings();
  return std::any_of(w.begin(), w.end(),
                     [&](const std::string& s) { return s.find(text) != std::string::npos; });
}

}  // namespace

TEST_CASE("a write past the end of the dynamics names the function, the index and the size") {
  ocp::Problem p;
  ocp::Phase& ph = p.addPhase("main");
  ph.setFinalTime(Bounds::fixed(1.0));
  ph.addState("x", {-1, 1});
  ph.addState("v", {-1, 1});
  ph.setDynamics([](const auto& in, auto& xdot) {
    xdot[0] = in.x[1];
    xdot[1] = in.x[0];
    xdot[2] = in.x[0];  // one state too many
  });
  const std::string e = tapingError(p);
  CHECK(e.find("phase 'main', dynamics (setDynamics)") != std::string::npos);
  CHECK(e.find("index 2 of dynamics (2 entries, valid indices 0..1)") != std::string::npos);
}

TEST_CASE("general node functions, constraint groups and endpoint functions are bounds-checked too") {
  SUBCASE("a path constraint written by addNodeFunction beyond the declared ones") {
    ocp::Problem p = restToRest();
    ocp::Phase& ph = p.phase(0);
    ph.declarePathConstraint("c", {-1, 1});
    ph.addNodeFunction([](const auto& in, auto& out) {
      out.path[0] = in.u[0];
      out.path[1] = in.u[0];
    });
    CHECK(tapingError(p).find("node function 2 (addNodeFunction): wrote index 1 of path (1 entries") !=
          std::string::npos);
  }
  SUBCASE("a group of path constraints written past its own rows") {
    ocp::Problem p = restToRest();
    p.phase(0).addPathConstraint("first", {-1, 1}, [](const auto& in) { return in.x[0]; });
    p.phase(0).addPathConstraints({"a", "b"}, {{-1, 1}, {-1, 1}}, [](const auto& in, auto& c) {
      c[0] = in.x[0];
      c[1] = in.x[1];
      c[2] = in.u[0];  // would land in the next group's rows
    });
    CHECK(tapingError(p).find("path constraints 'a'..'b': wrote index 2 of path[1..2] (2 entries") !=
          std::string::npos);
  }
  SUBCASE("a segment beyond the end and a vector of the wrong size") {
    ocp::Problem p = restToRest();
    p.phase(0).addNodeFunction([](const auto& in, auto& out) { out.integrands.segment(0, 2) = in.x; });
    CHECK(tapingError(p).find("wrote entries 0..1 of integrands (1 entries") != std::string::npos);
    ocp::Problem q = restToRest();
    q.phase(0).setDynamics([](const auto& in, auto& xdot) { xdot = in.u; });
    CHECK(tapingError(q).find("wrote 1 values of dynamics (2 entries") != std::string::npos);
  }
  SUBCASE("a boundary constraint group and a Mayer term") {
    ocp::Problem p = restToRest();
    p.addBoundaryConstraints({"b"}, {Bounds::fixed(0)}, [](const auto& e, auto& c) {
      c[0] = e.phase(0).x0[0];
      c[-1] = e.phase(0).x0[1];
    });
    CHECK(tapingError(p).find("boundary constraints 'b'..'b': wrote index -1 of boundary constraints") !=
          std::string::npos);
  }
}

TEST_CASE("after an out-of-range write, the next problem tapes and solves") {
  ocp::Problem bad = restToRest();
  bad.phase(0).addNodeFunction([](const auto& in, auto& out) { out.path[0] = in.u[0]; });
  CHECK(tapingError(bad).find("wrote index 0 of path (0 entries)") != std::string::npos);
  const nlp::OcpResult r = nlp::solveOcp(restToRest(), {Mesh::uniform(4, 3)});
  CHECK(r.success);
  CHECK(r.objective == doctest::Approx(6.0).epsilon(1e-8));
}

/// A guess of every column of restToRest (a guess that lacks columns is warned about too).
ocp::Guess restToRestGuess() {
  ocp::Guess guess;
  guess.phases.resize(1);
  guess.phases[0].time = {0.0, 1.0};
  guess.phases[0].columns = {{"x", {0.0, 1.0}}, {"v", {0.0, 0.0}}, {"u", {0.0, 0.0}}};
  return guess;
}

TEST_CASE("a well-posed problem gives no warnings") {
  Transcription tr(restToRest(), {Mesh::uniform(2, 3)}, restToRestGuess());
  CHECK(tr.warnings().empty());
}

TEST_CASE("an unset final time, no objective, an unbounded control and an extra guess phase are warned") {
  ocp::Problem p;
  ocp::Phase& ph = p.addPhase("main");
  ph.addState("x", {-10, 10}, Bounds::fixed(0), Bounds::fixed(1));
  ph.addControl("u", Bounds::free());
  ph.addControl("w", {0, ocp::kInfinity});  // bounded below: not warned
  ph.setDynamics([](const auto& in, auto& xdot) { xdot[0] = in.u[0] + in.u[1]; });
  ocp::Guess guess;
  guess.phases.resize(3);
  Transcription tr(p, {Mesh::uniform(2, 3)}, guess);
  CHECK(warns(tr, "phase 'main': final time not set, so fixed at tf = 1"));
  CHECK(warns(tr, "the problem has no objective"));
  CHECK(warns(tr, "control 'u' has no finite bound at any node"));
  CHECK_FALSE(warns(tr, "control 'w'"));
  CHECK(warns(tr, "guess has 3 phases for a problem of 1: guess phases 1..2 ignored"));
  // The warnings reach the result (and the progress stream) of a solve.
  const nlp::OcpResult r = nlp::solveOcp(p, {Mesh::uniform(2, 3)}, guess);
  CHECK(r.warnings == tr.warnings());
}

TEST_CASE("node bounds that bound a control at some node silence the unbounded-control warning") {
  ocp::Problem p = restToRest();
  p.phase(0).addControl("free", Bounds::free());
  p.phase(0).setNodeBounds([](const ocp::NodeInfo& node, ocp::NodeBounds& b) {
    if (node.node == 0) b.control_upper[1] = 1.0;
  });
  ocp::Guess guess = restToRestGuess();
  guess.phases[0].columns["free"] = {0.0, 0.0};
  Transcription tr(p, {Mesh::uniform(2, 3)}, guess);
  CHECK(tr.warnings().empty());
}

TEST_CASE("the accurate-tolerance preset reaches the discretization's accuracy, the defaults stop short") {
  // The brachistochrone on one interval of degree 12: the discretization's objective error is ~6e-14
  // (docs/ocp.md), so what remains is Ipopt's.
  const auto t = testing::makeTestProblem("brachistochrone");
  const std::vector<Mesh> mesh = {Mesh::uniform(1, 12)};
  nlp::OcpSolveOptions accurate;
  accurate.solver.ipopt = nlp::accurateToleranceOptions();
  const auto exact = nlp::solveOcp(t.problem, mesh, t.guess, accurate);
  const auto loose = nlp::solveOcp(t.problem, mesh, t.guess);
  REQUIRE(exact.success);
  REQUIRE(loose.success);
  const double exact_error = std::abs(exact.objective - t.objective);
  const double loose_error = std::abs(loose.objective - t.objective);
  MESSAGE("objective error: default tolerances " << loose_error << ", accurate preset " << exact_error);
  CHECK(exact_error < 1e-12);
  CHECK(loose_error > 10 * exact_error);
}
