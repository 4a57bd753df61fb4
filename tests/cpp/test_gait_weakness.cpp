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
