// The configuration file: defaults, round trip, and the exact error of each kind of mistake.
#include <doctest/doctest.h>

#include <fstream>
#include <string>
#include <vector>

#include "crutchgait/run/config_file.hpp"
#include "crutchgait/user_error.hpp"

using crutchgait::UserError;
using crutchgait::run::configToToml;
using crutchgait::run::parseConfigToml;
using crutchgait::run::readConfigFile;

namespace {

std::string errorOf(const std::string& text) {
  try {
    parseConfigToml(text, "run.toml");
  } catch (const UserError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("an empty file and a three-line file are valid runs with the documented defaults") {
  const auto c = parseConfigToml("", "empty.toml");
  CHECK(c.model.subject == "female_160cm_60kg");
  CHECK(c.gait.pattern == crutchgait::gait::Pattern::SwingThrough);
  CHECK(c.gait.stride == 1.0);
  CHECK(c.gait.speed == 0.6);
  CHECK(c.mesh.intervals == 50);
  CHECK(c.mesh.degree == 3);
  const auto three =
      parseConfigToml("[gait]\npattern = \"three-point\"\ninjured_side = \"left\"\n", "three.toml");
  CHECK(three.gait.pattern == crutchgait::gait::Pattern::ThreePoint);
  CHECK(three.gait.injured_side == crutchgait::gait::Side::Left);
}

TEST_CASE("configToToml parses back to the same configuration") {
  auto c = parseConfigToml(
      "[actuation]\ntype = \"mtg\"\n[actuation.weakness]\nknee_extension_r = 0.4\n"
      "[solver.ipopt]\nmu_strategy = \"adaptive\"\nmax_cpu_time = 100.0\nacceptable_iter = 10\n"
      "[gait]\nspeed = 0.75\n",
      "in.toml");
  const std::string text = configToToml(c);
  const auto back = parseConfigToml(text, "back.toml");
  CHECK(configToToml(back) == text);
  CHECK(back.actuation.weakness.at("knee_extension_r") == 0.4);
  CHECK(std::get<std::string>(back.solver.ipopt.at("mu_strategy")) == "adaptive");
  CHECK(std::get<double>(back.solver.ipopt.at("max_cpu_time")) == 100.0);
  CHECK(std::get<int>(back.solver.ipopt.at("acceptable_iter")) == 10);
  CHECK(back.gait.speed == 0.75);
}

TEST_CASE("numbers are written so that they read back to the same double") {
  for (const char* speed :
       {"0.61234567890123456", "0.6000000000000001", "0.1", "0.30000000000000004", "1.2345678901234567"}) {
    const auto c = parseConfigToml(std::string("[gait]\nspeed = ") + speed + "\n", "in.toml");
    const auto back = parseConfigToml(configToToml(c), "back.toml");
    CHECK_MESSAGE(back.gait.speed == c.gait.speed, speed);
  }
}

TEST_CASE("a missing file names the file") {
  try {
    readConfigFile("/nonexistent/run.toml");
    FAIL("no error");
  } catch (const UserError& e) {
    CHECK(std::string(e.what()) ==
          "/nonexistent/run.toml: cannot read the configuration file (no such file)");
  }
}

TEST_CASE("each kind of mistake gives its exact error") {
  struct Case {
    std::string text;
    std::string error;
  };
  const std::vector<Case> cases = {
      // unknown keys, with the closest valid key
      {"[gait]\nstrid = 1.0\n",
       "run.toml: gait.strid: unknown key (did you mean 'gait.stride'?); valid keys here: 'injured_side', "
       "'pattern', 'periodicity', 'relaxed_tolerance_deg', 'speed', 'stride'"},
      {"[gaitt]\nstride = 1.0\n",
       "run.toml: gaitt: unknown key (did you mean 'gait'?); valid keys here: 'actuation', 'contact', "
       "'gait', "
       "'guess', 'mesh', 'model', 'objective', 'output', 'patient', 'solver', 'weight_bearing'"},
      {"[mesh]\nintervalls = 40\n",
       "run.toml: mesh.intervalls: unknown key (did you mean 'mesh.intervals'?); valid keys here: 'degree', "
       "'intervals', 'max_intervals', 'max_passes', 'refine', 'tolerance'"},
      {"[objective]\nzzz = 1.0\n",
       "run.toml: objective.zzz: unknown key; valid keys here: 'accelerations', 'effort', 'foot_slip', "
       "'grf_rate', 'jerk', 'joint_power', 'protection', 'residuals'"},
      // wrong types
      {"[gait]\nstride = \"long\"\n", "run.toml: gait.stride: value 'long': expected a number"},
      {"[mesh]\nintervals = 50.5\n", "run.toml: mesh.intervals: value 50.5: expected an integer"},
      {"[output]\nplots = 1\n", "run.toml: output.plots: value 1: expected true or false"},
      {"gait = 3\n", "run.toml: gait: value 3: expected a table [gait]"},
      {"[gait]\npattern = 2\n",
       "run.toml: gait.pattern: value 2: expected one of 'swing-through', 'three-point', 'four-point', "
       "'two-point'"},
      {"[solver.ipopt]\nmu_init = [1, 2]\n",
       "run.toml: solver.ipopt.mu_init: value an array: expected a string, integer or number"},
      {"[solver.ipopt]\nmax_iter = 5\n",
       "run.toml: solver.ipopt.max_iter: this option is set by solver.max_iterations: set it there"},
      {"[solver.ipopt]\nlinear_solver = \"ma57\"\n",
       "run.toml: solver.ipopt.linear_solver: this option is set by solver.linear_solver: set it there"},
      {"[solver.ipopt]\nmu_init = nan\n",
       "run.toml: solver.ipopt.mu_init: value nan: expected a finite number"},
      {"[solver.ipopt]\nacceptable_iter = 10000000000\n",
       "run.toml: solver.ipopt.acceptable_iter: value 10000000000: expected an integer in [-2147483648, "
       "2147483647] (Ipopt's int)"},
      {"[actuation]\ntype = \"mtg\"\nweakness = 0.5\n",
       "run.toml: actuation.weakness: value 0.5: expected a table of muscle group or generator name = scale "
       "factor > 0"},
      // values out of range or not among the choices
      {"[gait]\nspeed = 0.0\n", "run.toml: gait.speed: value 0.0: expected a number in [0.05, 3.0]"},
      {"[gait]\nstride = -1\n", "run.toml: gait.stride: value -1.0: expected a number in [0.1, 3.0]"},
      {"[mesh]\ndegree = 0\n", "run.toml: mesh.degree: value 0: expected an integer in [1, 10]"},
      {"[mesh]\nintervals = 3\n", "run.toml: mesh.intervals: value 3: expected an integer in [4, 2000]"},
      {"[solver]\ntolerance = 0\n", "run.toml: solver.tolerance: value 0.0: expected a number in (0.0, 1.0]"},
      {"[gait]\npattern = \"hopping\"\n",
       "run.toml: gait.pattern: value 'hopping': expected one of 'swing-through', 'three-point', "
       "'four-point', "
       "'two-point'"},
      {"[actuation]\ntype = \"muscles\"\n",
       "run.toml: actuation.type: value 'muscles': expected one of 'torque_tau', 'torque_jerk', "
       "'mtg'"},
      {"[model]\ndimension = \"4d\"\n",
       "run.toml: model.dimension: value '4d': expected one of '2d', '2.5d', '3d'"},
      {"[solver]\nlinear_solver = \"ma99\"\n",
       "run.toml: solver.linear_solver: value 'ma99': expected one of 'mumps', 'ma27', 'ma57', "
       "'ma77', "
       "'ma86', 'ma97', 'pardiso'"},
      {"[actuation]\ntype = \"mtg\"\n[actuation.weakness]\nknee_extension_r = 0\n",
       "run.toml: actuation.weakness.knee_extension_r: value 0.0: expected a number > 0"},
      // inconsistent values
      {"[weight_bearing]\ninjured_foot_min = 0.4\ninjured_foot_max = 0.3\n",
       "run.toml: weight_bearing.injured_foot_min: value 0.4 is above weight_bearing.injured_foot_max = 0.3"},
      {"[weight_bearing]\ncrutch_max = 0.3\n",
       "run.toml: weight_bearing: the contacts in stance can carry only 0.6 body weights while the healthy "
       "foot swings in swing-through gait (injured_foot_max = 0.3, crutch_max = 0.3; need >= 1)"},
      {"[gait]\npattern = \"three-point\"\n[weight_bearing]\ncrutch_max = 0.3\ninjured_foot_max = 0.2\n",
       "run.toml: weight_bearing: the contacts in stance can carry only 0.8 body weights while the healthy "
       "foot swings in three-point gait (injured_foot_max = 0.2, crutch_max = 0.3; need >= 1)"},
      {"[gait]\nstride = 2.5\n",
       "run.toml: gait.stride: value 2.5 m cannot be reached by the legs of a 1.6 m subject (at most 2.04 "
       "m)"},
      {"[model]\nheight = 1.7\n",
       "run.toml: model.height: is set, but model.subject is 'female_160cm_60kg': set model.subject = "
       "\"custom\" "
       "to give your own height and mass"},
      {"[model]\nsubject = \"custom\"\nmass = 70.0\n",
       "run.toml: model.height: a custom subject needs a height in [0.5, 2.5] m, got 0.0"},
      {"[guess]\ntype = \"solution\"\n", "run.toml: guess.file: guess.type 'solution' needs a file"},
      {"[guess]\nfile = \"old/result.json\"\n",
       "run.toml: guess.file: is set, but guess.type is 'parametric' (which uses no file)"},
      {"[actuation]\ntype = \"mtg\"\n[actuation.joint_max_torque]\nknee_angle_l = 50.0\n",
       "run.toml: actuation.joint_max_torque: is set, but actuation.type is 'mtg': an MTG's capacity comes "
       "from its parameter set (scale it with actuation.weakness)"},
      {"[model]\nsubject = \"giant\"\n",
       "run.toml: model.subject: value 'giant': expected one of 'female_160cm_60kg', "
       "'male_185cm_80kg', "
       "'custom'"},
      // syntax
      {"[gait\nstride = 1\n", "SYNTAX"},
  };
  CHECK(cases.size() >= 25);
  for (const Case& c : cases) {
    CAPTURE(c.text);
    const std::string error = errorOf(c.text);
    if (c.error == "SYNTAX")
      CHECK(error.rfind("run.toml: TOML syntax error at line 1, column", 0) == 0);
    else
      CHECK(error == c.error);
  }
}

TEST_CASE("beside model.file, a key the model file decides is an error, and none of them is recorded") {
  CHECK(errorOf("[model]\nfile = \"m.toml\"\ndimension = \"3d\"\n") ==
        "run.toml: model.dimension: is set, but model.file is set: the model file decides the model (its "
        "bodies, joints, masses, crutches and so its dimension); leave model.dimension out");
  // Also at the value a default would have: it would be recorded as what was solved.
  for (const std::string key : {"dimension = \"2d\"", "subject = \"female_160cm_60kg\"", "crutch_mass = 0.5",
                                "crutch_length = 1.1", "sex = \"male\"", "height = 1.7", "mass = 70.0"}) {
    CAPTURE(key);
    const std::string error = errorOf("[model]\nfile = \"m.toml\"\n" + key + "\n");
    CHECK(error.find("is set, but model.file is set") != std::string::npos);
  }
  auto config = parseConfigToml("[model]\nfile = \"m.toml\"\n", "in.toml");
  const std::string text = configToToml(config);
  CHECK(text.find("dimension") == std::string::npos);
  CHECK(text.find("subject") == std::string::npos);
  CHECK(text.find("m.toml") != std::string::npos);
  CHECK(configToToml(parseConfigToml(text, "back.toml")) == text);
  config.model.dimension = crutchgait::biomech::Dimension::D3;  // built in code: the value is checked
  CHECK_THROWS_WITH(crutchgait::run::validateConfig(config, "code"),
                    doctest::Contains("code: model.dimension: is set, but model.file is set"));
}

TEST_CASE("solver.max_wall_time is a number of seconds >= 0 that Ipopt options cannot set") {
  CHECK(parseConfigToml("[solver]\nmax_wall_time = 2.5\n", "run.toml").solver.max_wall_time == 2.5);
  CHECK(parseConfigToml("", "run.toml").solver.max_wall_time == 0.0);
  CHECK(errorOf("[solver]\nmax_wall_time = -1.0\n").find("run.toml: solver.max_wall_time: value -1") == 0);
  CHECK(errorOf("[solver.ipopt]\nmax_wall_time = 5.0\n") ==
        "run.toml: solver.ipopt.max_wall_time: this option is set by solver.max_wall_time: set it there");
}
