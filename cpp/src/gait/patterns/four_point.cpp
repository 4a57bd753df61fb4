// Four-point gait: one limb at a time, the crutch opposite the injured leg, the injured foot, the crutch on
// the injured side, the healthy foot (injured right: left crutch, right foot, right crutch, left foot), so
// that three limbs carry the body at every instant and each limb is loaded for most of the cycle. The
// slowest and most stable crutch pattern; the injured foot within its weight-bearing limits.
#include <algorithm>

#include "crutchgait/gait/pattern.hpp"
#include "crutchgait/gait/problem.hpp"
#include "pattern_constraints.hpp"

namespace crutchgait::gait {

namespace {

// Each limb swings 20 % of the cycle, with 5 % of four-limb support between two swings.
const Window kOppositeCrutch{0.025, 0.225}, kInjuredFoot{0.275, 0.475}, kSameSideCrutch{0.525, 0.725},
    kHealthyFoot{0.775, 0.975};
// Minimum loads in stance [body weights], away from the limb's own swing by more than kLoadMargin: without
// them the solver unloads the crutches and the injured foot for ~45 % of the cycle and walks on the healthy
// foot alone. The healthy foot's minimum matters too: without it the 0.6 m/s case took 298 iterations to a
// worse optimum (or fell into restoration with the left side injured).
constexpr double kCrutchMinimum = 0.1, kHealthyMinimum = 0.1, kLoadMargin = 0.05;

class FourPoint final : public GaitPattern {
 public:
  Pattern id() const override { return Pattern::FourPoint; }
  std::string name() const override { return "four-point"; }
  std::string description() const override {
    return "one limb at a time: opposite crutch, injured foot, same-side crutch, healthy foot";
  }

  ContactSchedule schedule(Side injured) const override {
    ContactSchedule s;
    s.setSwing(crutchOf(opposite(injured)), {kOppositeCrutch});
    s.setSwing(footOf(injured), {kInjuredFoot});
    s.setSwing(crutchOf(injured), {kSameSideCrutch});
    s.setSwing(footOf(opposite(injured)), {kHealthyFoot});
    return s;
  }

  /// bounded: the injured foot at least its minimum while the healthy foot swings, and through its stance.
  void addConstraints(GaitProblem& g) const override {
    addMinimumInjuredLoad(g, {kHealthyFoot});
    const WeightBearingConfig& wb = g.config.weight_bearing;
    std::array<double, 4> minimum{};
    minimum[static_cast<int>(Limb::RightCrutch)] = minimum[static_cast<int>(Limb::LeftCrutch)] =
        kCrutchMinimum;
    minimum[static_cast<int>(footOf(opposite(g.injuredSide())))] = kHealthyMinimum;
    if (wb.mode == WeightBearingMode::Bounded)
      minimum[static_cast<int>(footOf(g.injuredSide()))] = std::min(wb.injured_foot_min, wb.injured_foot_max);
    addMinimumStanceLoads(g, minimum, kLoadMargin);
  }
};

}  // namespace

const GaitPattern& fourPointPattern() {
  static const FourPoint pattern;
  return pattern;
}

}  // namespace crutchgait::gait
