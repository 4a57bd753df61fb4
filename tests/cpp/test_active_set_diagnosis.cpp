// The active-set diagnosis names exactly the dependent rows of a transcribed problem: a duplicated boundary
// constraint, a constraint on fixed variables only, a path constraint that repeats an active (or violated)
// bound; a problem without one has full rank; active bounds are counted by variable.
#include <doctest/doctest.h>

#include <algorithm>

#include "crutchgait/nlp/active_set_diagnosis.hpp"
#include "crutchgait/ocp/problem.hpp"
#include "crutchgait/transcription/transcription.hpp"

using namespace crutchgait;
using transcription::Mesh;
using transcription::Transcription;

namespace {

constexpr int kIntervals = 4, kDegree = 3;
constexpr int kPoints = kIntervals * kDegree;  // collocation points M
constexpr double kControlLimit = 50.0;

/// The double integrator x' = v, v' = u on [0, 1] from rest at 0 to rest at 1, its end conditions written
/// as boundary constraints (the states are free at both ends).
ocp::Problem restToRest() {
  ocp::Problem p;
  ocp::Phase& ph = p.addPhase("main");
  ph.setFinalTime(ocp::Bounds::fixed(1.0));
  ph.addState("x", {-10, 10});
  ph.addState("v", {-10, 10});
  ph.addControl("u", {-kControlLimit, kControlLimit});
  ph.setDynamics([](const auto& in, auto& xdot) {
    xdot[0] = in.x[1];
    xdot[1] = in.u[0];
  });
  ph.addIntegral("effort", [](const auto& in) { return 0.5 * in.u[0] * in.u[0]; });
  p.addBoundaryConstraint("start_position", ocp::Bounds::fixed(0),
                          [](const auto& e) { return e.phase(0).x0[0]; });
  p.addBoundaryConstraint("start_speed", ocp::Bounds::fixed(0),
                          [](const auto& e) { return e.phase(0).x0[1]; });
  p.addBoundaryConstraint("end_position", ocp::Bounds::fixed(1),
                          [](const auto& e) { return e.phase(0).xf[0]; });
  p.addBoundaryConstraint("end_speed", ocp::Bounds::fixed(0), [](const auto& e) { return e.phase(0).xf[1]; });
  return p;
}

ocp::Guess lineGuess() {
  ocp::PhaseGuess g;
  g.time = {0.0, 1.0};
  g.columns["x"] = {0.0, 1.0};
  g.columns["v"] = {1.0, 1.0};
  g.columns["u"] = {0.0, 0.0};
  ocp::Guess guess;
  guess.phases.push_back(g);
  return guess;
}

nlp::ActiveSetDiagnosis diagnose(const ocp::Problem& problem) {
  Transcription tr(problem, {Mesh::uniform(kIntervals, kDegree)}, lineGuess());
  return nlp::diagnoseActiveSet(tr, tr.initialPoint());
}

const nlp::ActiveBoundGroup* group(const nlp::ActiveSetDiagnosis& d, const std::string& name) {
  const auto it =
      std::find_if(d.bounds.begin(), d.bounds.end(), [&](const auto& b) { return b.name == name; });
  return it == d.bounds.end() ? nullptr : &*it;
}

}  // namespace

TEST_CASE("a problem without dependent constraints has full rank") {
  const auto d = diagnose(restToRest());
  const int variables = 2 + 3 * kPoints + 2;  // t0, tf, (x, v, u) per collocation point, final (x, v)
  CHECK(d.variables == variables);
  CHECK(d.fixed_variables == 2);  // t0, tf
  CHECK(d.equalities == 2 * kPoints + 4);
  CHECK(d.active_bounds == 0);
  CHECK(d.dependent_count == 0);
  CHECK(d.dependent.empty());
  CHECK(d.rank == d.active_rows);
  CHECK(d.degrees_of_freedom == variables - (2 + 2 * kPoints + 4));
  const auto* t0 = group(d, "t0");
  REQUIRE(t0);
  CHECK(t0->fixed == 1);
  CHECK(d.format().find("dependent rows: 0") != std::string::npos);
}

TEST_CASE("a duplicated boundary constraint is the one dependent row, a combination of its original") {
  ocp::Problem p = restToRest();
  p.addBoundaryConstraint("end_position_again", ocp::Bounds::fixed(1),
                          [](const auto& e) { return e.phase(0).xf[0]; });
  const auto d = diagnose(p);
  CHECK(d.dependent_count == 1);
  CHECK(d.rank == d.active_rows - 1);
  REQUIRE(d.dependent.size() == 1);
  const nlp::DependentRow& r = d.dependent[0];
  CHECK(r.name == "end_position_again");
  CHECK(r.kind == nlp::ActiveKind::Equality);
  REQUIRE(r.terms.size() == 1);
  CHECK(r.terms[0].name == "end_position");
  CHECK(r.terms[0].coefficient == doctest::Approx(1.0));
  CHECK(r.residual < 1e-12);
  CHECK(d.format().find("end_position_again (equality) = 1 x end_position") != std::string::npos);
}

TEST_CASE("a dependent combination of several rows names them all") {
  // x(1) - x(0) = 1 follows from start_position and end_position.
  ocp::Problem p = restToRest();
  p.addBoundaryConstraint("travel", ocp::Bounds::fixed(1),
                          [](const auto& e) { return e.phase(0).xf[0] - e.phase(0).x0[0]; });
  const auto d = diagnose(p);
  REQUIRE(d.dependent.size() == 1);
  const nlp::DependentRow& r = d.dependent[0];
  CHECK(r.name == "travel");
  std::vector<std::string> names;
  for (const auto& t : r.terms) names.push_back(t.name);
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"end_position", "start_position"});
  CHECK(r.residual < 1e-12);
}

TEST_CASE("a constraint on fixed variables only is dependent, with no earlier rows") {
  ocp::Problem p = restToRest();
  p.addBoundaryConstraint("duration", ocp::Bounds::fixed(1),
                          [](const auto& e) { return e.phase(0).tf - e.phase(0).t0; });
  const auto d = diagnose(p);
  REQUIRE(d.dependent.size() == 1);
  CHECK(d.dependent[0].name == "duration");
  CHECK(d.dependent[0].terms.empty());
  CHECK(d.dependent[0].norm == 0.0);
  CHECK(d.format().find("fixed variables only") != std::string::npos);
}

TEST_CASE("an active bound is listed, and a path constraint that repeats it depends on it") {
  ocp::Problem p = restToRest();
  p.phase(0).addPathConstraint("thrust_limit", {-ocp::kInfinity, kControlLimit},
                               [](const auto& in) { return in.u[0]; });
  Transcription tr(p, {Mesh::uniform(kIntervals, kDegree)}, lineGuess());
  Eigen::VectorXd x = tr.initialPoint();
  const int node = 5;
  x[tr.controlVariable(0, node, 0)] = kControlLimit;
  nlp::Multipliers multipliers;
  multipliers.constraints = Eigen::VectorXd::Zero(tr.constraintCount());
  multipliers.constraints[tr.pathConstraint(0, node, 0)] = 3.5;
  const auto d = nlp::diagnoseActiveSet(tr, x, &multipliers);
  CHECK(d.active_bounds == 1);
  CHECK(d.active_inequalities == 1);
  const auto* u = group(d, "u");
  REQUIRE(u);
  CHECK(u->upper == 1);
  CHECK(u->lower == 0);
  REQUIRE(d.dependent.size() == 1);
  const nlp::DependentRow& r = d.dependent[0];
  CHECK(r.name == "thrust_limit[0, 5]");
  CHECK(r.kind == nlp::ActiveKind::ConstraintUpper);
  CHECK(r.multiplier == 3.5);
  REQUIRE(r.terms.size() == 1);
  CHECK(r.terms[0].name == "u[0, 5]");
  CHECK(d.format().find("u: 0 / 1 / 0") != std::string::npos);
}

TEST_CASE("a bound or inequality the point violates is active; one just inside it is not") {
  ocp::Problem p = restToRest();
  p.phase(0).addPathConstraint("thrust_floor", {-20.0, ocp::kInfinity},
                               [](const auto& in) { return in.u[0]; });
  Transcription tr(p, {Mesh::uniform(kIntervals, kDegree)}, lineGuess());
  Eigen::VectorXd x = tr.initialPoint();
  x[tr.controlVariable(0, 2, 0)] = -kControlLimit - 1.0;  // beyond the variable bound and the floor
  x[tr.controlVariable(0, 7, 0)] = -20.0 + 1e-3;          // inside the floor by 1e-3 x 20: not active
  const auto d = nlp::diagnoseActiveSet(tr, x);
  CHECK(d.active_bounds == 1);
  CHECK(d.active_inequalities == 1);
  REQUIRE(d.dependent.size() == 1);
  CHECK(d.dependent[0].name == "thrust_floor[0, 2]");
  CHECK(d.dependent[0].kind == nlp::ActiveKind::ConstraintLower);
}

TEST_CASE("a point of the wrong size is an error") {
  Transcription tr(restToRest(), {Mesh::uniform(kIntervals, kDegree)}, lineGuess());
  CHECK_THROWS_AS(nlp::diagnoseActiveSet(tr, Eigen::VectorXd::Zero(3)), std::invalid_argument);
}
