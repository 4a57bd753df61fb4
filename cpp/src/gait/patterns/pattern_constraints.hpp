// Constraints that several gait patterns share, each a pattern's choice.
#pragma once

#include <vector>

#include "crutchgait/gait/problem.hpp"

namespace crutchgait::gait {

/// bounded weight bearing: the injured foot carries at least weight_bearing.injured_foot_min body weights
/// within `windows` (e.g. while the healthy foot swings).
void addMinimumInjuredLoad(GaitProblem& problem, const std::vector<Window>& windows);

}  // namespace crutchgait::gait
