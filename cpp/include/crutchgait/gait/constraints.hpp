// The constraints every crutch-gait problem has, whatever its pattern: inverse dynamics equals the
// actuators, pelvis residuals, contact forces equal the contact laws, swing clearance, no crutch-tip
// sliding in stance, paired crutches moving symmetrically, crutches beside the body (models with lateral
// motion), and periodicity over the cycle. Docs: docs/gait.md.
#pragma once

#include "crutchgait/gait/problem.hpp"

namespace crutchgait::gait {

inline constexpr double kSwingClearance = 0.015;  // m: contact points above the ground in swing

/// Declares the generic path-constraint groups on the problem's phase, in a fixed order.
void addGenericConstraints(GaitProblem& problem);

/// Periodicity: every state but the forward translation returns to its initial value (full), or the
/// joints within gait.relaxed_tolerance_deg (relaxed).
void addPeriodicity(GaitProblem& problem);

}  // namespace crutchgait::gait
