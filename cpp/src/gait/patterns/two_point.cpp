// Two-point gait: each crutch moves with the opposite foot, like the arm swing of normal walking: the
// injured foot with the opposite crutch, then the healthy foot with the crutch on the injured side (injured
// right: right foot and left crutch, then left foot and right crutch); the injured foot within its
// weight-bearing limits. No minimum load on the injured foot: it sits at its cap while the healthy foot
// swings anyway, and a minimum made the 0.5 m/s case end locally infeasible (the foot lifted at one node).
#include "crutchgait/gait/pattern.hpp"

namespace crutchgait::gait {

namespace {

const Window kFirst{0.05, 0.45}, kSecond{0.55, 0.95};

class TwoPoint final : public GaitPattern {
 public:
  Pattern id() const override { return Pattern::TwoPoint; }
  std::string name() const override { return "two-point"; }
  std::string description() const override {
    return "each crutch with the opposite foot, the injured foot first";
  }

  ContactSchedule schedule(Side injured) const override {
    ContactSchedule s;
    s.setSwing(footOf(injured), {kFirst});
    s.setSwing(crutchOf(opposite(injured)), {kFirst});
    s.setSwing(footOf(opposite(injured)), {kSecond});
    s.setSwing(crutchOf(injured), {kSecond});
    return s;
  }
};

}  // namespace

const GaitPattern& twoPointPattern() {
  static const TwoPoint pattern;
  return pattern;
}

}  // namespace crutchgait::gait
