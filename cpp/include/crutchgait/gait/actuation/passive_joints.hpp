// Passive joint torques of the actuated coordinates for the ideal-torque actuations: PredSim's exponential
// range-limit torques (Falisse et al. 2019, after Anderson & Pandy 2001) plus linear damping, the same rows
// the muscle torque generators carry. Without them a joint range is a free hard stop: the optimizer parks
// ankles and toes on their bounds at no cost. actuation.passive_torques = false turns them off.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "crutchgait/biomech/passive_torque.hpp"

namespace crutchgait::gait {

struct GaitConfig;

/// The passive torque of one coordinate: limit torques where the set has a row for it, and damping.
struct PassiveJoint {
  std::optional<biomech::PassiveLimitParameters> limits;
  double damping = 0.0;  ///< N m s/rad

  template <class S>
  S torque(const S& q, const S& qd) const {
    S tau = biomech::jointDampingTorque(damping, qd);
    if (limits) tau += biomech::passiveLimitTorque(*limits, q);
    return tau;
  }
};

/// One entry per coordinate name (empty when actuation.passive_torques is false).
std::vector<PassiveJoint> passiveJointsFor(const GaitConfig& config, const std::vector<std::string>& names);

}  // namespace crutchgait::gait
