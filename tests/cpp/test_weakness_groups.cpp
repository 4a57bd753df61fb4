// Patient weakness by muscle group or generator name (gait/actuation/weakness_groups.hpp), and its round
// trip through the configuration writer.
#include <doctest/doctest.h>

#include <algorithm>

#include "crutchgait/gait/actuation/mtg.hpp"
#include "crutchgait/gait/actuation/weakness_groups.hpp"
#include "crutchgait/gait/problem.hpp"
#include "crutchgait/run/config_file.hpp"
#include "crutchgait/user_error.hpp"

using namespace crutchgait;

namespace {

struct ModelGroups {
  std::vector<gait::WeaknessGroup> groups;
  std::string of(const std::string& generator) const {
    for (const auto& g : groups)
      if (g.generator == generator) return g.name;
    return "";
  }
};

ModelGroups groupsOf(const std::string& dimension) {
  const gait::GaitConfig config = run::parseConfigToml(
      "[model]\ndimension = \"" + dimension + "\"\n[actuation]\ntype = \"mtg\"\n", "w.toml");
  return {gait::weaknessGroupsFor(config)};
}

}  // namespace

TEST_CASE("muscle groups are <joint>_<direction>_<side>, unique, one per generator") {
  const ModelGroups m = groupsOf("3d");
  CHECK(m.of("knee_angle_r:extension") == "knee_extension_r");
  CHECK(m.of("hip_flexion_l:flexion") == "hip_flexion_l");
  CHECK(m.of("hip_adduction_r:abduction") == "hip_abduction_r");
  CHECK(m.of("ankle_angle_r:plantarflexion") == "ankle_plantarflexion_r");
  CHECK(m.of("arm_flex_r:flexion") == "shoulder_flexion_r");
  CHECK(m.of("elbow_flex_l:extension") == "elbow_extension_l");
  CHECK(m.of("lumbar_extension:flexion") == "back_flexion");
  CHECK(m.of("lumbar_bending:positive") == "lumbar_bending_positive");  // a sign is no direction
  CHECK(m.of("arm_rot_r:negative") == "arm_rot_negative_r");
  for (const auto& g : m.groups) {
    INFO(g.generator, " -> ", g.name);
    CHECK(std::count_if(m.groups.begin(), m.groups.end(), [&](const auto& o) { return o.name == g.name; }) ==
          1);
  }
}

TEST_CASE("a weakness table by group and by generator name; unknown or repeated names are clear errors") {
  const ModelGroups m = groupsOf("2d");
  const auto out =
      gait::generatorWeakness(m.groups, {{"knee_extension_r", 0.5}, {"ankle_angle_l:plantarflexion", 0.7}});
  CHECK(out.size() == 2);
  CHECK(out.at("knee_angle_r:extension") == 0.5);
  CHECK(out.at("ankle_angle_l:plantarflexion") == 0.7);
  try {
    gait::generatorWeakness(m.groups, {{"knee_extenson_r", 0.5}});
    FAIL("an unknown name must throw");
  } catch (const UserError& e) {
    const std::string text = e.what();
    CHECK(text.find("actuation.weakness.knee_extenson_r") != std::string::npos);
    CHECK(text.find("did you mean 'knee_extension_r'") != std::string::npos);
  }
  CHECK_THROWS_AS(
      gait::generatorWeakness(m.groups, {{"knee_extension_r", 0.5}, {"knee_angle_r:extension", 0.4}}),
      UserError);
}

TEST_CASE("weakness by generator name survives the configuration writer (quoted keys)") {
  const gait::GaitConfig c = run::parseConfigToml(
      "[actuation]\ntype = \"mtg\"\n[actuation.weakness]\n\"knee_angle_r:extension\" = 0.5\nhip_flexion_l = "
      "0.8\n"
      "[gait]\nspeed = 0.6000000000000001\n",
      "w.toml");
  const gait::GaitConfig back = run::parseConfigToml(run::configToToml(c), "back.toml");
  CHECK(back.actuation.weakness == c.actuation.weakness);
  CHECK(back.gait.speed == c.gait.speed);  // numbers written in shortest round-trip form
  CHECK(back.gait.speed != 0.6);
}
