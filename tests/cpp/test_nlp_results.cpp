// Every solve returns a complete result with the right status: infeasible, iteration limit, interrupted
// (SIGINT, stop file, callback); option handling; guesses, warm starts and scaling reports.
#include <doctest/doctest.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "crutchgait/nlp/ocp_solver.hpp"
#include "crutchgait/testing/scratch_path.hpp"
#include "crutchgait/testing/test_problems.hpp"
#include "crutchgait/user_error.hpp"

using namespace crutchgait;
using transcription::Mesh;

namespace {

void checkComplete(const nlp::OcpResult& r, int states, int controls) {
  REQUIRE(r.phases.size() == 1);
  const auto& ph = r.phases[0];
  CHECK(ph.states.rows() == ph.time.size());
  CHECK(ph.states.cols() == states);
  CHECK(ph.controls.cols() == controls);
  CHECK(ph.controls.rows() == ph.control_time.size());
  CHECK(ph.states.allFinite());
  CHECK(!r.nlp.history.empty());
  CHECK(r.nlp.x.size() == r.variables);
  CHECK(r.nlp.timing.total > 0.0);
  CHECK(r.nlp.timing.nlp_evaluation > 0.0);
  CHECK(r.nlp.timing.nlp_evaluation <= r.nlp.timing.total);
  CHECK(r.nlp.linear_solver == "mumps");
  CHECK(!r.objective_terms.empty());
  CHECK(!r.status_text.empty());
}

testing::TestProblem infeasibleProblem() {
  // Unit distance in unit time with |v| <= 0.1: no feasible point.
  auto t = testing::makeTestProblem("min_energy");
  ocp::Problem p;
  ocp::Phase& ph = p.addPhase("main");
  ph.setFinalTime(ocp::Bounds::fixed(1.0));
  ph.addState("x", {-10, 10}, ocp::Bounds::fixed(0), ocp::Bounds::fixed(1));
  ph.addState("v", {-0.1, 0.1}, ocp::Bounds::fixed(0), ocp::Bounds::fixed(0));
  ph.addControl("u", {-50, 50});
  ph.setDynamics([](const auto& in, auto& xdot) {
    xdot[0] = in.x[1];
    xdot[1] = in.u[0];
  });
  ph.addIntegral("effort", [](const auto& in) { return 0.5 * in.u[0] * in.u[0]; });
  t.problem = p;
  return t;
}

}  // namespace

TEST_CASE("an infeasible problem reports 'infeasible' with named violations") {
  const auto t = infeasibleProblem();
  const auto r = nlp::solveOcp(t.problem, {Mesh::uniform(5, 3)}, t.guess);
  CHECK(r.status == nlp::SolveStatus::Infeasible);
  CHECK(r.status_text == "infeasible");
  CHECK_FALSE(r.success);
  checkComplete(r, 2, 1);
  REQUIRE(!r.worst_violations.empty());
  CHECK(r.max_violation > 1e-3);
  CHECK(r.worst_violations[0].violation == doctest::Approx(r.max_violation));
  const std::string& name = r.worst_violations[0].name;
  CHECK((name.find("defect(") == 0 || name.find("[0, ") != std::string::npos));
}

TEST_CASE("the iteration limit reports 'maximum iterations' and the last iterate") {
  const auto t = testing::makeTestProblem("brachistochrone");
  nlp::OcpSolveOptions options;
  options.solver.ipopt.set("max_iter", 3);
  const auto r = nlp::solveOcp(t.problem, {Mesh::uniform(5, 3)}, t.guess, options);
  CHECK(r.status == nlp::SolveStatus::MaximumIterations);
  CHECK(r.status_text == "maximum iterations");
  CHECK(r.iterations == 3);
  CHECK(r.nlp.history.size() == 4);  // iterations 0..3
  checkComplete(r, 3, 1);
  CHECK(r.phases[0].tf != doctest::Approx(t.guess.phases[0].time.back()));  // moved from the guess
}

TEST_CASE("SIGINT during a solve stops it cleanly with status 'interrupted'") {
  const auto t = testing::makeTestProblem("brachistochrone");
  nlp::OcpSolveOptions options;
  options.solver.on_iteration = [](const nlp::IterationRecord& it) {
    if (it.iteration == 2) std::raise(SIGINT);
    return true;
  };
  const auto r = nlp::solveOcp(t.problem, {Mesh::uniform(5, 3)}, t.guess, options);
  CHECK(r.status == nlp::SolveStatus::Interrupted);
  CHECK(r.status_text == "interrupted");
  CHECK(r.nlp.stop_reason == "SIGINT");
  CHECK(r.iterations == 2);
  checkComplete(r, 3, 1);
}

TEST_CASE("a stop file and an iteration callback stop the solve") {
  const auto t = testing::makeTestProblem("brachistochrone");
  const std::string stop = crutchgait::testing::scratchPath("crutchgait_test_stop").string();
  std::filesystem::remove(stop);
  nlp::OcpSolveOptions options;
  options.solver.stop_file = stop;
  options.solver.on_iteration = [&](const nlp::IterationRecord& it) {
    if (it.iteration == 1) std::fclose(std::fopen(stop.c_str(), "w"));
    return true;
  };
  const auto r = nlp::solveOcp(t.problem, {Mesh::uniform(5, 3)}, t.guess, options);
  std::filesystem::remove(stop);
  CHECK(r.status_text == "interrupted");
  CHECK(r.nlp.stop_reason == "stop file " + stop);
  CHECK(r.iterations == 1);
  checkComplete(r, 3, 1);

  options.solver.stop_file.clear();
  options.solver.on_iteration = [](const nlp::IterationRecord& it) { return it.iteration < 4; };
  const auto r2 = nlp::solveOcp(t.problem, {Mesh::uniform(5, 3)}, t.guess, options);
  CHECK(r2.status_text == "interrupted");
  CHECK(r2.nlp.stop_reason == "callback");
  CHECK(r2.iterations == 4);
}

TEST_CASE("options pass through; bad options and unavailable linear solvers are errors") {
  const auto t = testing::makeTestProblem("lqr");
  nlp::OcpSolveOptions options;
  options.solver.ipopt.set("hessian_approximation", "limited-memory").set("tol", 1e-9);
  std::ostringstream progress;
  options.solver.progress = &progress;
  const auto r = nlp::solveOcp(t.problem, {Mesh::uniform(5, 4)}, t.guess, options);
  CHECK(r.success);
  CHECK(r.nlp.hessian_approximation == "limited-memory");
  CHECK(r.nlp.timing.hessian_evaluations == 0);
  CHECK(r.objective == doctest::Approx(t.objective).epsilon(1e-6));
  CHECK(progress.str().find("objective") != std::string::npos);
  CHECK(progress.str().find("\n   1 ") != std::string::npos);

  nlp::OcpSolveOptions bad;
  bad.solver.ipopt.set("no_such_option", 3);
  CHECK_THROWS_WITH_AS(nlp::solveOcp(t.problem, {Mesh::uniform(3, 3)}, t.guess, bad),
                       doctest::Contains("no_such_option: value 3"), crutchgait::UserError);
  nlp::OcpSolveOptions hsl;
  hsl.solver.ipopt.set("linear_solver", "ma57");
  if (!std::filesystem::exists("/usr/lib/libhsl.so") && !std::filesystem::exists("/usr/local/lib/libhsl.so"))
    CHECK_THROWS_WITH_AS(nlp::solveOcp(t.problem, {Mesh::uniform(3, 3)}, t.guess, hsl),
                         doctest::Contains("libhsl.so"), crutchgait::UserError);
  nlp::OcpSolveOptions wsmp;
  wsmp.solver.ipopt.set("linear_solver", "wsmp");
  CHECK_THROWS_WITH_AS(nlp::solveOcp(t.problem, {Mesh::uniform(3, 3)}, t.guess, wsmp),
                       doctest::Contains("linear_solver: value 'wsmp': expected mumps"),
                       crutchgait::UserError);
}

TEST_CASE("a guess with missing columns warns and names them; unknown parameters are errors") {
  auto t = testing::makeTestProblem("brachistochrone");
  t.guess.phases[0].columns.erase("v");
  t.guess.phases[0].columns.erase("theta");
  t.guess.phases[0].columns["typo"] = std::vector<double>(t.guess.phases[0].time.size(), 0.0);
  transcription::Transcription tr(t.problem, {Mesh::uniform(4, 3)}, t.guess);
  REQUIRE(tr.warnings().size() == 2);
  CHECK(tr.warnings()[0].find("v, theta") != std::string::npos);
  CHECK(tr.warnings()[1].find("typo") != std::string::npos);
  // Missing v: from its initial-bound midpoint (0) to its path midpoint (v free at the end: [0, 20] -> 10).
  CHECK(tr.initialPoint()[tr.stateVariable(0, 0, 2)] == doctest::Approx(0.0));
  CHECK(tr.initialPoint()[tr.stateVariable(0, tr.collocationPoints(0), 2)] == doctest::Approx(10.0));
  ocp::Guess bad = t.guess;
  bad.parameters["nope"] = 1.0;
  CHECK_THROWS_WITH(transcription::Transcription(t.problem, {Mesh::uniform(2, 3)}, bad),
                    doctest::Contains("nope"));
}

TEST_CASE("a solution interpolated onto a finer mesh warm-starts the refined solve") {
  const auto t = testing::makeTestProblem("brachistochrone");
  nlp::OcpSolveOptions options;
  options.solver.ipopt.set("tol", 1e-10);
  const auto coarse = nlp::solveOcp(t.problem, {Mesh::uniform(4, 3)}, t.guess, options);
  REQUIRE(coarse.success);
  const Mesh fine = Mesh::uniform(12, 4);
  const ocp::Guess warm = nlp::guessFromSolution(coarse, {fine});
  // The interpolant reproduces the coarse solution at its own nodes and is close to the cycloid elsewhere.
  const auto& ph = coarse.phases[0];
  for (int j = 0; j < ph.time.size(); ++j)
    CHECK((ph.stateAt(ph.time[j]) - ph.states.row(j).transpose()).norm() < 1e-12);
  CHECK((ph.stateAt(0.3) - t.states(0.3 * ph.tf / t.final_time)).norm() < 2e-2);
  const auto refined = nlp::solveOcp(t.problem, {fine}, warm, options);
  const auto cold = nlp::solveOcp(t.problem, {fine}, t.guess, options);
  REQUIRE(refined.success);
  REQUIRE(cold.success);
  CHECK(refined.iterations < cold.iterations);
  CHECK(refined.objective == doctest::Approx(t.objective).epsilon(1e-8));
}

TEST_CASE("scaling from bounds, from the guess and from the user is reported") {
  const auto t = testing::makeTestProblem("brachistochrone");
  transcription::TranscriptionOptions options;
  transcription::Transcription by_bounds(t.problem, {Mesh::uniform(3, 3)}, t.guess, options);
  const auto find = [](const transcription::ScalingReport& r, const std::string& name) {
    for (const auto& e : r.variables)
      if (e.name == name) return e;
    for (const auto& e : r.constraints)
      if (e.name == name) return e;
    FAIL("no scaling entry " << name);
    return transcription::ScaleEntry{};
  };
  CHECK(find(by_bounds.scaling(), "main.v").magnitude == doctest::Approx(20.0));
  CHECK(find(by_bounds.scaling(), "main.v").source == "bounds");
  CHECK(find(by_bounds.scaling(), "main.defect(v)").magnitude == doctest::Approx(20.0));
  CHECK(by_bounds.variableScaling()[by_bounds.stateVariable(0, 2, 2)] == doctest::Approx(1.0 / 20.0));
  options.scaling.mode = transcription::ScalingMode::Guess;
  options.scaling.variable_magnitudes["x"] = 3.0;
  transcription::Transcription by_guess(t.problem, {Mesh::uniform(3, 3)}, t.guess, options);
  CHECK(find(by_guess.scaling(), "main.v").source == "guess");
  CHECK(find(by_guess.scaling(), "main.v").magnitude == doctest::Approx(std::sqrt(2 * 9.81)));
  CHECK(find(by_guess.scaling(), "main.x").source == "user");
  CHECK(by_guess.scaling().format().find("main.x  3  user") != std::string::npos);
  options.scaling.variable_magnitudes["not_a_variable"] = 1.0;
  CHECK_THROWS_WITH(transcription::Transcription(t.problem, {Mesh::uniform(3, 3)}, t.guess, options),
                    doctest::Contains("not_a_variable"));
  // Scaled and unscaled solves reach the same optimum.
  nlp::OcpSolveOptions none;
  none.transcription.scaling.mode = transcription::ScalingMode::None;
  const auto a = nlp::solveOcp(t.problem, {Mesh::uniform(6, 3)}, t.guess, none);
  const auto b = nlp::solveOcp(t.problem, {Mesh::uniform(6, 3)}, t.guess);
  REQUIRE(a.success);
  REQUIRE(b.success);
  CHECK(a.objective == doctest::Approx(b.objective).epsilon(1e-7));
  CHECK(a.nlp.constraint_multipliers.size() == b.nlp.constraint_multipliers.size());
}

TEST_CASE("problem definition errors name the entry") {
  ocp::Problem p;
  ocp::Phase& ph = p.addPhase("walk");
  ph.addState("q", {-1, 1});
  CHECK_THROWS_WITH(ph.addState("q", {-1, 1}), doctest::Contains("'q' is already used"));
  CHECK_THROWS_WITH(ph.addControl("u", {2, 1}), doctest::Contains("control 'u' path"));
  CHECK_THROWS_WITH(p.validate(), doctest::Contains("no dynamics"));
  ph.setDynamics([](const auto&, auto&) {});
  CHECK_THROWS_WITH(transcription::Transcription(p, {Mesh::uniform(2, 2)}), doctest::Contains("state 'q'"));
  CHECK_THROWS_WITH(Mesh::uniform(0, 3), doctest::Contains("0 intervals"));
  CHECK_THROWS_WITH((Mesh{{0.0, 0.7, 0.5, 1.0}, {2, 2, 2}}.validate()), doctest::Contains("breaks[2]"));
}
