// Two-point gait: each crutch moves with the opposite foot, left crutch with the right foot, then right
// crutch with the left foot, like the arm swing of normal walking; the injured foot within its
// weight-bearing limits.
#include "crutchgait/gait/pattern.hpp"
#include "crutchgait/gait/problem.hpp"
#include "pattern_constraints.hpp"

namespace crutchgait::gait {

namespace {

const Window kFirst{0.05, 0.45}, kSecond{0.55, 0.95};

class TwoPoint final : public GaitPattern {
 public:
  Pattern id() const override { return Pattern::TwoPoint; }
  std::string name() const override { return "two-point"; }
  std::string description() const override {
    return "each crutch with the opposite foot: left crutch and right foot, then right crutch and left foot";
  }

  ContactSchedule schedule(Side /*injured*/) const override {
    ContactSchedule s;
    s.setSwing(Limb::LeftCrutch, {kFirst});
    s.setSwing(Limb::RightFoot, {kFirst});
    s.setSwing(Limb::RightCrutch, {kSecond});
    s.setSwing(Limb::LeftFoot, {kSecond});
    return s;
  }

  void addConstraints(GaitProblem& g) const override {
    addMinimumInjuredLoad(g, g.schedule.swing(footOf(opposite(g.injuredSide()))));
  }
};

}  // namespace

const GaitPattern& twoPointPattern() {
  static const TwoPoint pattern;
  return pattern;
}

}  // namespace crutchgait::gait
