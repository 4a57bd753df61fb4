// Swing-through gait: the injured foot never touches the ground. From crutch strike, the body swings
// through on the crutches while the healthy foot swings; the foot lands ahead, then the crutches swing
// forward while the healthy foot carries the body.
#include <cmath>

#include "crutchgait/gait/pattern.hpp"

namespace crutchgait::gait {

namespace {

constexpr double kDeg = M_PI / 180.0;

class SwingThrough final : public GaitPattern {
 public:
  Pattern id() const override { return Pattern::SwingThrough; }
  std::string name() const override { return "swing-through"; }
  std::string description() const override {
    return "both crutches together, then the healthy foot; the injured foot never touches the ground";
  }

  ContactSchedule schedule(Side injured) const override {
    ContactSchedule s;
    s.setSwing(footOf(opposite(injured)), {{0.05, 0.45}});
    s.setSwing(footOf(injured), {{0.0, 1.0}});
    s.setSwing(Limb::RightCrutch, {{0.55, 0.95}});
    s.setSwing(Limb::LeftCrutch, {{0.55, 0.95}});
    s.bears_weight[static_cast<int>(footOf(injured))] = false;
    return s;
  }

  /// Cost terms alone let the injured leg swing like a pendulum or fold onto a bound: it is held forward
  /// and flexed.
  void coordinateBounds(const std::string& coordinate, Side injured, ocp::Bounds& b) const override {
    const std::string s = suffix(injured);
    if (coordinate == "hip_flexion" + s) b = {0.0, 40 * kDeg};
    if (coordinate == "knee_angle" + s) b = {-90 * kDeg, -30 * kDeg};
  }

  void guessPose(const multibody::Model& m, Side injured, Eigen::VectorXd& pose) const override {
    const std::string s = suffix(injured);
    for (const auto& [joint, angle] :
         {std::pair{"hip_flexion", 0.35}, {"knee_angle", -1.0}, {"ankle_angle", 0.0}})
      if (m.hasCoordinate(joint + s)) pose[m.coordinateIndex(joint + s)] = angle;
  }
};

}  // namespace

const GaitPattern& swingThroughPattern() {
  static const SwingThrough pattern;
  return pattern;
}

}  // namespace crutchgait::gait
