// --set KEY=VALUE: keys set over a configuration's, each checked as a configuration key, tables merged.
#include <doctest/doctest.h>

#include <string>

#include "crutchgait/run/config_file.hpp"
#include "crutchgait/run/config_overrides.hpp"
#include "crutchgait/user_error.hpp"

using crutchgait::UserError;
using crutchgait::run::parseConfigToml;
using crutchgait::run::withOverrides;

namespace {

std::string errorOf(const std::string& assignment) {
  try {
    (void)withOverrides("", {assignment}, "run.toml");
  } catch (const UserError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("overrides replace values and merge into tables, keeping the file's other keys") {
  const std::string file =
      "[actuation]\ntype = \"mtg\"\n[gait]\npattern = \"three-point\"\nspeed = 0.8\n[actuation.weakness]\n"
      "hip_flexion_r = 0.5\n";
  const auto config = parseConfigToml(
      withOverrides(
          file,
          {"gait.speed=1.1", "actuation.weakness.\"knee_angle_r:extension\"=0.25", "solver.max_iterations=7"},
          "run.toml"),
      "run.toml");
  CHECK(config.gait.speed == 1.1);
  CHECK(crutchgait::run::configToToml(config).find("pattern = 'three-point'") != std::string::npos);
  CHECK(config.solver.max_iterations == 7);
  CHECK(config.actuation.weakness.at("hip_flexion_r") == 0.5);
  CHECK(config.actuation.weakness.at("knee_angle_r:extension") == 0.25);
  CHECK(withOverrides(file, {}, "run.toml") == file);
  // The later of two assignments of one key wins.
  CHECK(parseConfigToml(withOverrides(file, {"gait.speed=1.1", "gait.speed=1.3"}, "run.toml"), "run.toml")
            .gait.speed == 1.3);
}

TEST_CASE("an override's mistake names --set, the key and what was expected") {
  CHECK(errorOf("solver.max_iteratons=5").find("--set") == 0);
  CHECK(errorOf("solver.max_iteratons=5").find("solver.max_iteratons") != std::string::npos);
  CHECK(errorOf("gait.speed=-1").find("gait.speed") != std::string::npos);
  CHECK(errorOf("gait.pattern=three-point").find("a string in quotes") != std::string::npos);
  CHECK(errorOf("gait.speed").find("key=value") != std::string::npos);
  CHECK(errorOf("=3").find("key=value") != std::string::npos);
  // A mistake the assignment makes about another key of the file is said of the file.
  try {
    (void)withOverrides("[actuation.joint_max_torque]\nknee_angle_r = 50.0\n", {"actuation.type=\"mtg\""},
                        "run.toml");
    FAIL("expected a UserError");
  } catch (const UserError& e) {
    CHECK(std::string(e.what()).find("run.toml: actuation.joint_max_torque") == 0);
  }
}
