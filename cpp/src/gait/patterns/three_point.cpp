// Three-point gait: the crutches move with the injured foot. They swing together in the first half of the
// cycle, the healthy foot in the second half, when the injured foot (within its weight-bearing limits) and
// the crutches share the load.
#include "crutchgait/gait/pattern.hpp"
#include "crutchgait/gait/problem.hpp"
#include "crutchgait/multibody.hpp"
#include "pattern_constraints.hpp"

namespace crutchgait::gait {

namespace {

constexpr double kCrutchFollow = 0.05;  // m: crutch tips near the injured foot outside its swing
const Window kSwing{0.05, 0.45}, kHealthySwing{0.55, 0.95};

class ThreePoint final : public GaitPattern {
 public:
  Pattern id() const override { return Pattern::ThreePoint; }
  std::string name() const override { return "three-point"; }
  std::string description() const override {
    return "both crutches with the injured foot, then the healthy foot; the injured foot partially loaded";
  }

  ContactSchedule schedule(Side injured) const override {
    ContactSchedule s;
    s.setSwing(footOf(opposite(injured)), {kHealthySwing});
    s.setSwing(footOf(injured), {kSwing});
    s.setSwing(Limb::RightCrutch, {kSwing});
    s.setSwing(Limb::LeftCrutch, {kSwing});
    return s;
  }
  std::vector<Window> meshWindows() const override { return {kHealthySwing}; }

  void addConstraints(GaitProblem& g) const override {
    addMinimumInjuredLoad(g, {kHealthySwing});
    addCrutchFollow(g);
    addInitialFootSeparation(g);
  }

 private:
  /// Outside the injured foot's swing, both crutch tips stay within kCrutchFollow of the injured ankle
  /// along the walking direction.
  static void addCrutchFollow(GaitProblem& g) {
    PathConstraintGroup group;
    for (const char* side : {"r", "l"})
      group.rows.push_back({std::string("crutch_follow_") + side, ocp::Bounds::free(), kCrutchFollow});
    const multibody::Model* m = g.model.get();
    const int ankle = m->pointIndex(std::string("ankle_centre") + suffix(g.injuredSide()));
    const int tips[2] = {m->pointIndex("crutch_tip_r"), m->pointIndex("crutch_tip_l")};
    group.evaluate = [m, ankle, tips](const NodeContext& n, OutputSlice& out) {
      const AD ankle_x = multibody::pointPosition<AD>(*m, *n.data, ankle).x();
      for (int k = 0; k < 2; ++k) out[k] = multibody::pointPosition<AD>(*m, *n.data, tips[k]).x() - ankle_x;
    };
    const GaitProblem* gp = &g;
    group.bounds_at = [gp](double s, PathBoundsSlice& b) {
      if (gp->schedule.inSwing(footOf(gp->injuredSide()), s)) return;
      b.lower.setConstant(-kCrutchFollow);
      b.upper.setConstant(kCrutchFollow);
    };
    g.addPathGroup(std::move(group));
  }

  /// The cycle starts as the healthy foot has just landed, half a stride (+-10 %) ahead of the injured one.
  static void addInitialFootSeparation(GaitProblem& g) {
    const multibody::Model* m = g.model.get();
    const int healthy = m->pointIndex(std::string("ankle_centre") + suffix(opposite(g.injuredSide())));
    const int injured = m->pointIndex(std::string("ankle_centre") + suffix(g.injuredSide()));
    const double half = 0.5 * g.config.gait.stride;
    g.ocp.addBoundaryConstraint("initial_foot_separation", {half - 0.1 * half, half + 0.1 * half},
                                [m, healthy, injured](const auto& in) {
                                  multibody::Data<AD> data(*m);
                                  multibody::forwardKinematics<AD>(*m, data,
                                                                   in.phase(0).x0.segment(0, m->nq()));
                                  return multibody::pointPosition<AD>(*m, data, healthy).x() -
                                         multibody::pointPosition<AD>(*m, data, injured).x();
                                });
  }
};

}  // namespace

const GaitPattern& threePointPattern() {
  static const ThreePoint pattern;
  return pattern;
}

}  // namespace crutchgait::gait
