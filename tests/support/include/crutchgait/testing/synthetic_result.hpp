// A GaitResult without a solver, for testing and documenting the output layer: a reference model moving
// along smooth periodic (sine) trajectories, with contact forces that carry exactly what the motion needs
// (their sum is m (a_com - g), shared between feet and crutches by a smooth swing-through-like rule, with
// the centres of pressure shifted so the pelvis moment balances) and joint torques from inverse dynamics
// with those forces. Deterministic.
#pragma once

#include <string>

#include "crutchgait/gait/result.hpp"

namespace crutchgait::testing {

struct SyntheticResultOptions {
  std::string subject = "female_160cm_60kg";
  std::string dimension = "2d";
  int nodes = 41;    ///< state nodes over the cycle
  bool mtg = false;  ///< MTG actuation: activations and torque components are filled in
  bool success = true;
  int iterations = 24;  ///< length of the synthetic iteration history (iterations 0..N)
};

gait::GaitResult syntheticGaitResult(const SyntheticResultOptions& options = {});

}  // namespace crutchgait::testing
