#include "pattern_constraints.hpp"

#include <algorithm>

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

}  // namespace crutchgait::gait
