// Warm starts of the crutch-gait problem from a result folder (guess.type = "solution"): the default case
// restarted from its own result stays at its optimum, and a neighbouring case (5 % faster, same mesh) starts
// from it with a fraction of the iterations of its own cold start (measured here, not assumed).
#include <doctest/doctest.h>

#include <filesystem>

#include "crutchgait/gait/physics_checks.hpp"
#include "crutchgait/gait/solve.hpp"
#include "crutchgait/io/nlp_iterate_file.hpp"
#include "crutchgait/run/config_file.hpp"
#include "crutchgait/run/result_folder.hpp"
#include "crutchgait/testing/scratch_path.hpp"

using namespace crutchgait;
namespace fs = std::filesystem;

namespace {

/// The default example (examples/swing_through_2d.toml: every key at its default, 30 intervals).
gait::GaitConfig defaultCase() {
  return run::parseConfigToml(
      "[gait]\npattern = \"swing-through\"\ninjured_side = \"right\"\n[mesh]\nintervals = 30\n", "ci.toml");
}

gait::GaitConfig fromSolution(gait::GaitConfig config, const fs::path& folder) {
  config.guess.type = gait::GuessType::Solution;
  config.guess.file = folder.string();
  return config;
}

}  // namespace

TEST_CASE(
    "the default case from its own result folder: optimal at once; 5 % faster: a fraction of a cold start") {
  const fs::path folder = crutchgait::testing::scratchPath("crutchgait_test_gait_warm_start");
  fs::remove_all(folder);
  const gait::GaitResult cold = gait::solveGait(defaultCase());
  INFO(cold.ocp.summary());
  REQUIRE(cold.ocp.status_text == "optimal");
  run::writeResultFolder(cold, folder.string());
  REQUIRE(fs::is_regular_file(folder / io::kNlpIterateFile));

  const gait::GaitResult again = gait::solveGait(fromSolution(defaultCase(), folder));
  INFO(again.ocp.summary());
  CHECK(again.ocp.warm_start.find("with its multipliers") != std::string::npos);
  CHECK(again.ocp.status_text == "optimal");
  CHECK(again.ocp.iterations <= 5);
  CHECK(again.ocp.objective == doctest::Approx(cold.ocp.objective).epsilon(1e-6));

  gait::GaitConfig faster = defaultCase();
  faster.gait.speed *= 1.05;
  const gait::GaitResult faster_cold = gait::solveGait(faster);
  const gait::GaitResult faster_warm = gait::solveGait(fromSolution(faster, folder));
  INFO("faster, cold: ", faster_cold.ocp.summary());
  INFO("faster, warm: ", faster_warm.ocp.summary());
  REQUIRE(faster_cold.ocp.status_text == "optimal");
  CHECK(faster_warm.ocp.status_text == "optimal");
  CHECK(faster_warm.ocp.iterations < faster_cold.ocp.iterations / 2);
  // The problem has several local optima (faster, cold: 0.588 after 106 iterations; from the default
  // case's optimum: 0.584), so the two need not agree; the warm one must be a valid gait.
  for (const auto& c : gait::physicsChecks(faster_warm))
    CHECK_MESSAGE(c.passed(), c.name, " = ", c.value, " > ", c.limit);
  fs::remove_all(folder);
}
