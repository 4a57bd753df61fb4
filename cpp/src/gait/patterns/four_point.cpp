// Four-point gait: one limb at a time, left crutch, right foot, right crutch, left foot, so that three limbs
// carry the body at every instant and each limb is loaded for most of the cycle. The slowest and most
// stable crutch pattern; the injured foot within its weight-bearing limits.
#include "crutchgait/gait/pattern.hpp"
#include "crutchgait/gait/problem.hpp"
#include "pattern_constraints.hpp"

namespace crutchgait::gait {

namespace {

const Window kLeftCrutch{0.025, 0.225}, kRightFoot{0.275, 0.475}, kRightCrutch{0.525, 0.725},
    kLeftFoot{0.775, 0.975};

class FourPoint final : public GaitPattern {
 public:
  Pattern id() const override { return Pattern::FourPoint; }
  std::string name() const override { return "four-point"; }
  std::string description() const override {
    return "one limb at a time: left crutch, right foot, right crutch, left foot";
  }

  ContactSchedule schedule(Side /*injured*/) const override {
    ContactSchedule s;
    s.setSwing(Limb::LeftCrutch, {kLeftCrutch});
    s.setSwing(Limb::RightFoot, {kRightFoot});
    s.setSwing(Limb::RightCrutch, {kRightCrutch});
    s.setSwing(Limb::LeftFoot, {kLeftFoot});
    return s;
  }

  void addConstraints(GaitProblem& g) const override {
    addMinimumInjuredLoad(g, g.schedule.swing(footOf(opposite(g.injuredSide()))));
  }
};

}  // namespace

const GaitPattern& fourPointPattern() {
  static const FourPoint pattern;
  return pattern;
}

}  // namespace crutchgait::gait
