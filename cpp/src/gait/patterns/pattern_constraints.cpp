#include "pattern_constraints.hpp"

#include <algorithm>
#include <cmath>

namespace crutchgait::gait {

void addMinimumInjuredLoad(GaitProblem& g, const std::vector<Window>& windows) {
  if (g.config.weight_bearing.mode != WeightBearingMode::Bounded) return;
  const int state = g.layout.grf_state + static_cast<int>(footOf(g.injuredSide()));
  const double minimum = g.config.weight_bearing.injured_foot_min * g.body_weight;
  g.node_bounds_rules.push_back([state, minimum, windows](const ocp::NodeInfo& node, ocp::NodeBounds& b) {
    if (std::any_of(windows.begin(), windows.end(), [&](const Window& w) { return w.contains(node.s); }))
      b.state_lower[state] = minimum;
  });
}

namespace {

/// Distance in cycle fraction from s to the nearest edge of the windows, across the cycle's end.
double distanceToEdge(const std::vector<Window>& windows, double s) {
  double nearest = 1.0;
  for (const Window& w : windows)
    nearest = std::min({nearest, std::fmod(s - w.end + 2.0, 1.0), std::fmod(w.start - s + 2.0, 1.0)});
  return nearest;
}

}  // namespace

void addMinimumStanceLoads(GaitProblem& g, const std::array<double, 4>& minimum, double margin) {
  const GaitProblem* gp = &g;
  g.node_bounds_rules.push_back([gp, minimum, margin](const ocp::NodeInfo& node, ocp::NodeBounds& b) {
    for (Limb limb : kLimbs) {
      const double share = minimum[static_cast<int>(limb)];
      const auto& windows = gp->schedule.swing(limb);
      if (share <= 0.0 || gp->schedule.inSwing(limb, node.s) || distanceToEdge(windows, node.s) <= margin)
        continue;
      double& lower = b.state_lower[gp->layout.grf_state + static_cast<int>(limb)];
      lower = std::max(lower, share * gp->body_weight);
    }
  });
}

}  // namespace crutchgait::gait
