// Built-in continuation (gait/continuation.hpp): the path from the easier neighbour to the target, and a
// run whose direct solve stalls reaching the target through it, every stage warm-started with primal and
// dual values and recorded.
#include <doctest/doctest.h>

#include "crutchgait/gait/continuation.hpp"
#include "crutchgait/gait/solve.hpp"
#include "crutchgait/run/config_file.hpp"

using namespace crutchgait;

namespace {

gait::GaitConfig configOf(const std::string& toml) {
  return run::parseConfigToml(toml, "continuation.toml");
}

}  // namespace

TEST_CASE("continuation path: from the reference gait to the target in steps of at most 25 %") {
  SUBCASE("the reference gait is its own neighbour: nothing to continue from") {
    CHECK(gait::continuationPath(configOf("")).empty());
  }
  SUBCASE("speed 1.2 m/s, stride 1.4 m, cap 0.1: neighbour, then equal steps, the target exactly last") {
    const gait::GaitConfig target = configOf(
        "[gait]\nspeed = 1.2\nstride = 1.4\n[weight_bearing]\ninjured_foot_max = 0.1\ninjured_foot_min = "
        "0.05\n");
    const std::vector<gait::GaitConfig> path = gait::continuationPath(target);
    // speed 0.6 -> 1.2 is a factor 2: log(2) / log(1.25) = 3.1 -> 4 steps.
    REQUIRE(path.size() == 5);
    CHECK(path.front().gait.speed == 0.6);
    CHECK(path.front().gait.stride == 1.0);
    CHECK(path.front().weight_bearing.injured_foot_max == 0.3);
    CHECK(path.back().gait.speed == 1.2);
    CHECK(path.back().gait.stride == 1.4);
    CHECK(path.back().weight_bearing.injured_foot_min == 0.05);
    for (size_t k = 1; k < path.size(); ++k) {
      CHECK(path[k].gait.speed / path[k - 1].gait.speed <= 1.25 + 1e-12);
      CHECK(path[k].weight_bearing.injured_foot_min <= path[k].weight_bearing.injured_foot_max);
      CHECK(path[k].model.height == target.model.height);  // only the gait moves, never the patient
    }
  }
  SUBCASE("a small change is one step") {
    const std::vector<gait::GaitConfig> path = gait::continuationPath(configOf("[gait]\nstride = 0.9\n"));
    REQUIRE(path.size() == 2);
    CHECK(path.back().gait.stride == 0.9);
  }
}

TEST_CASE("stall rule: a violation above 10 through the first 100 iterations, and only that") {
  CHECK_FALSE(gait::kStallRule.stalled(99, 1e3));  // too early to tell
  CHECK(gait::kStallRule.stalled(100, 10.5));
  CHECK_FALSE(gait::kStallRule.stalled(100, 9.5));  // came below once: progressing
  CHECK_FALSE(gait::kStallRule.stalled(250, 0.3));
}

TEST_CASE("a direct solve that stalls reaches the target through the neighbour, warm-started") {
  // 20 intervals keep it quick; 3 direct iterations cannot converge, so the run turns to continuation.
  const gait::GaitConfig config =
      configOf("[gait]\nspeed = 0.75\n[mesh]\nintervals = 20\n[solver]\ndirect_iterations = 3\n");
  const gait::GaitResult r = gait::solveGait(config);
  INFO(gait::describeStages(r.stages));
  REQUIRE(r.stages.size() == 3);
  CHECK(r.stages[0].name == "direct");
  CHECK(r.stages[0].iterations == 3);
  CHECK(r.stages[0].status == "maximum iterations");
  CHECK_FALSE(r.stages[0].success);
  CHECK(r.stages[1].name == "neighbour");
  CHECK(r.stages[1].speed == 0.6);
  CHECK(r.stages[1].warm_start.empty());  // the neighbour starts from the default guess
  CHECK(r.stages[2].name == "step 1 of 1");
  CHECK(r.stages[2].speed == 0.75);
  // The step starts from the neighbour's final iterate: every variable and multiplier carries over.
  CHECK(r.stages[2].warm_start.find("with its multipliers") != std::string::npos);
  REQUIRE(r.success());
  CHECK(r.config.gait.speed == 0.75);  // the result is the target's
  CHECK(r.config.solver.tolerance == config.solver.tolerance);
  int total = 0;
  for (const gait::SolveStage& s : r.stages) total += s.iterations;
  CHECK(r.totalIterations() == total);
  CHECK(r.ocp.iterations == r.stages.back().iterations);
  // Warm-started from a converged neighbour, the step costs less than the neighbour's cold start.
  CHECK(r.stages[2].iterations < r.stages[1].iterations);
}

TEST_CASE("continuation off: the direct solve only, its status as it ended") {
  const gait::GaitConfig config = configOf(
      "[gait]\nspeed = 0.75\n[mesh]\nintervals = 20\n[solver]\ncontinuation = \"off\"\nmax_iterations = 3\n");
  const gait::GaitResult r = gait::solveGait(config);
  REQUIRE(r.stages.size() == 1);
  CHECK(r.ocp.status == nlp::SolveStatus::MaximumIterations);
  CHECK_FALSE(r.success());
  CHECK(r.totalIterations() == 3);
}

TEST_CASE("a stop during the continuation ends the run: the direct solve's result, status interrupted") {
  const gait::GaitConfig config =
      configOf("[gait]\nspeed = 0.75\n[mesh]\nintervals = 20\n[solver]\ndirect_iterations = 3\n");
  gait::GaitSolveOptions options;
  int calls = 0;
  options.on_iteration = [&calls](const nlp::IterationRecord&) { return ++calls < 8; };
  const gait::GaitResult r = gait::solveGait(config, options);
  REQUIRE(r.stages.size() == 2);
  CHECK(r.stages[1].name == "neighbour");
  CHECK(r.ocp.status == nlp::SolveStatus::Interrupted);
  CHECK_FALSE(r.success());
  CHECK(r.config.gait.speed == 0.75);
}
