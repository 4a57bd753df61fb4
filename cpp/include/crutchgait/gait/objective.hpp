// The terms of the crutch-gait objective, as a table: each term's name, its configured weight, whether it is
// a cost per distance walked, and its integrand over the node context. docs/gait.md states each term.
#pragma once

#include <vector>

#include "crutchgait/gait/objective_term.hpp"

namespace crutchgait::gait {

class GaitProblem;

/// Every term with its configured weight (zero-weight terms included; the problem tapes the others).
std::vector<ObjectiveTerm> objectiveTerms(const GaitProblem& problem);

}  // namespace crutchgait::gait
