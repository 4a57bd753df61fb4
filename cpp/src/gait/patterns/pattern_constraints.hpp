// Constraints that several gait patterns share, each a pattern's choice.
#pragma once

#include <array>
#include <vector>

#include "crutchgait/gait/problem.hpp"

namespace crutchgait::gait {

/// bounded weight bearing: the injured foot carries at least weight_bearing.injured_foot_min body weights
/// within `windows` (e.g. while the healthy foot swings).
void addMinimumInjuredLoad(GaitProblem& problem, const std::vector<Window>& windows);

/// Every contact in stance, farther than `margin` (a fraction of the cycle) from its own swing windows,
/// carries at least `minimum[limb]` body weights: a pattern that loads each limb in turn stays that pattern
/// (the margin leaves the load transfer of double support free).
void addMinimumStanceLoads(GaitProblem& problem, const std::array<double, 4>& minimum, double margin);

}  // namespace crutchgait::gait
