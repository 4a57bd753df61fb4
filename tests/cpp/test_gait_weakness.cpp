// A weakened patient solved end to end: the weak muscle group never produces more than its scaled capacity,
// and the gait adapts to it (the weak group's peak moment drops against the same patient at full strength).
#include <doctest/doctest.h>

#include <cmath>

#include "crutchgait/gait/actuation/mtg.hpp"
#include "crutchgait/gait/problem.hpp"
#include "crutchgait/gait/solve.hpp"
#include "crutchgait/run/config_file.hpp"

using namespace crutchgait;

namespace {

const std::string kPatient =
    "[actuation]\ntype = \"mtg\"\n[mesh]\nintervals = 20\n";  // 2D swing-through, right leg injured

/// The healthy (left) knee's extensor: its pair index among the actuated coordinates and the column of
/// its active part in the result's MTG components.
struct Extensor {
  biomech::MtgPair pair;
  int component = -1;
  bool positive = true;
};

Extensor kneeExtensor(const gait::GaitConfig& config, const gait::GaitResult& r) {
  const multibody::Model model(gait::modelSpecFor(config));
  for (const biomech::MtgPair& p :
       gait::mtgPairsFor(config, model, gait::actuatedCoordinates(model), r.body_weight_n / 9.80665))
    if (p.coordinate == "knee_angle_l") {
      const bool positive = p.positive.name == "knee_angle_l:extension";
      return {
          p,
          r.mtg_components.column(positive ? "knee_angle_l:active_positive" : "knee_angle_l:active_negative"),
          positive};
    }
  FAIL("no knee_angle_l generator pair");
  return {};
}

double peakExtension(const gait::GaitResult& r, const Extensor& e) {
  return r.mtg_components.values.col(e.component).cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE(
    "weak healthy-knee extensors (knee_extension_l = 0.5): within their capacity, and the gait adapts") {
  const gait::GaitConfig strong = run::parseConfigToml(kPatient, "strong.toml");
  const gait::GaitConfig weak =
      run::parseConfigToml(kPatient + "[actuation.weakness]\nknee_extension_l = 0.5\n", "weak.toml");
  const gait::GaitResult s = gait::solveGait(strong), w = gait::solveGait(weak);
  INFO(s.status(), " / ", w.status());
  REQUIRE(s.success());
  REQUIRE(w.success());
  const Extensor e = kneeExtensor(weak, w);
  REQUIRE(e.component >= 0);
  CHECK((e.positive ? e.pair.positive : e.pair.negative).strength_scale == 0.5);
  const int q = w.coordinates.column("knee_angle_l");
  for (Eigen::Index k = 0; k < w.time.size(); ++k) {
    // Full activation of the weakened generator at this sample's angle and speed: its capacity.
    const double angle = w.coordinates.values(k, q), speed = w.speeds.values(k, q);
    const auto full =
        biomech::mtgTorque<double>(e.pair, e.positive ? 1.0 : 0.0, e.positive ? 0.0 : 1.0, angle, speed);
    const double capacity = std::abs(e.positive ? full.active_positive : full.active_negative);
    CHECK(std::abs(w.mtg_components.values(k, e.component)) <= capacity + 1e-6);
  }
  const double strong_peak = peakExtension(s, kneeExtensor(strong, s)), weak_peak = peakExtension(w, e);
  MESSAGE("healthy knee peak active extension moment: ", strong_peak, " N m at full strength, ", weak_peak,
          " N m at half");
  CHECK(weak_peak < 0.9 * strong_peak);
}

namespace {

/// Peak active torque of coordinate `name` in the direction of sign `sign` (actuator minus passive part).
double peakActive(const gait::GaitResult& r, const std::string& name, double sign) {
  const int a = r.joint_torques_actuator.column(name), p = r.joint_torques_passive.column(name);
  REQUIRE(a >= 0);
  Eigen::VectorXd active = r.joint_torques_actuator.values.col(a);
  if (p >= 0) active -= r.joint_torques_passive.values.col(p);
  return std::max(0.0, (sign * active).maxCoeff());
}

}  // namespace

TEST_CASE("ideal torques: a joint's own bound, scaled per direction by the weakness of that direction") {
  const std::string base = "[mesh]\nintervals = 20\n";  // the default ideal-torque swing-through
  const std::string own = "[actuation.joint_max_torque]\nknee_angle_l = 40.0\n";
  const gait::GaitConfig strong = run::parseConfigToml(base + own, "strong.toml");
  const gait::GaitConfig weak = run::parseConfigToml(
      base + own + "[actuation.weakness]\nknee_extension_l = 0.1\nhip_flexion_r = 0.5\n", "weak.toml");
  const multibody::Model model(gait::modelSpecFor(weak));
  const std::vector<int> actuated = gait::actuatedCoordinates(model);
  const std::vector<ocp::Bounds> bounds = gait::idealTorqueBounds(weak, model);
  const std::vector<biomech::MtgPair> pairs = gait::mtgPairsFor(weak, model, actuated, model.totalMass());
  double extension_sign = 0.0;
  for (size_t k = 0; k < actuated.size(); ++k) {
    const std::string& name = model.coordinates()[actuated[k]].name;
    const bool positive_extends = pairs[k].positive.name == name + ":extension";
    const bool positive_flexes = pairs[k].positive.name == name + ":flexion";
    INFO(name);
    if (name == "knee_angle_l") {
      extension_sign = positive_extends ? 1.0 : -1.0;
      CHECK((positive_extends ? bounds[k].upper : -bounds[k].lower) == doctest::Approx(4.0));
      CHECK((positive_extends ? -bounds[k].lower : bounds[k].upper) == doctest::Approx(40.0));
    } else if (name == "hip_flexion_r") {
      CHECK((positive_flexes ? bounds[k].upper : -bounds[k].lower) == doctest::Approx(150.0));
      CHECK((positive_flexes ? -bounds[k].lower : bounds[k].upper) == doctest::Approx(300.0));
    } else {
      CHECK(bounds[k].lower == -300.0);
      CHECK(bounds[k].upper == 300.0);
    }
  }
  REQUIRE(extension_sign != 0.0);
  const gait::GaitResult s = gait::solveGait(strong), w = gait::solveGait(weak);
  INFO(s.status(), " / ", w.status());
  REQUIRE(s.success());
  REQUIRE(w.success());
  const double strong_peak = peakActive(s, "knee_angle_l", extension_sign);
  const double weak_peak = peakActive(w, "knee_angle_l", extension_sign);
  MESSAGE("healthy knee peak active extension moment: ", strong_peak, " N m with bound 40, ", weak_peak,
          " N m with bound 4");
  CHECK(weak_peak <= 4.0 + 1e-6);
  CHECK(strong_peak > 4.0);  // the bound binds: the gait had to adapt
}

TEST_CASE("joint_max_torque names an actuated coordinate, and is not for MTGs") {
  const gait::GaitConfig typo =
      run::parseConfigToml("[actuation.joint_max_torque]\nknee_angle = 60.0\n", "typo.toml");
  const multibody::Model model(gait::modelSpecFor(typo));
  CHECK_THROWS_WITH_AS(gait::idealTorqueBounds(typo, model),
                       doctest::Contains("actuation.joint_max_torque.knee_angle"), UserError);
  CHECK_THROWS_WITH_AS(
      run::parseConfigToml("[actuation]\ntype = \"mtg\"\n[actuation.joint_max_torque]\nknee_angle_l = 60.0\n",
                           "mtg.toml"),
      doctest::Contains("actuation.joint_max_torque"), UserError);
}
