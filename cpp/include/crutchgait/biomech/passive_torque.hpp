// Passive joint torques: exponential limit torques (PredSim / Falisse 2019, after Anderson & Pandy 2001)
// plus linear damping, written directly in the OpenSim coordinate (no sign mapping needed).
#pragma once

#include <cmath>
#include <map>
#include <string>

namespace crutchgait::biomech {

/// τ_lim(q) = K1·exp(K2·(q − θ_upper)) + K3·exp(K4·(q − θ_lower)). The K1/K2 term resists motion past the
/// upper limit (K1 < 0, K2 > 0), the K3/K4 term past the lower one (K3 > 0, K4 < 0), as in Falisse et al.
/// 2019 after Anderson & Pandy 2001 (docs/sources.md).
struct PassiveLimitParameters {
  double k1 = 0.0;           ///< N·m
  double k2 = 0.0;           ///< 1/rad
  double k3 = 0.0;           ///< N·m
  double k4 = 0.0;           ///< 1/rad
  double theta_lower = 0.0;  ///< θ1 [rad]
  double theta_upper = 0.0;  ///< θ2 [rad]
};

/// Default linear joint damping [N·m·s/rad] (3dpredictsim dampingPass / dampingArm, PredSim default).
inline constexpr double kDefaultJointDamping = 0.1;

template <class S>
S passiveLimitTorque(const PassiveLimitParameters& p, const S& q) {
  using std::exp;
  return p.k1 * exp(p.k2 * (q - p.theta_upper)) + p.k3 * exp(p.k4 * (q - p.theta_lower));
}

/// −d·q̇: always opposes the coordinate's velocity.
template <class S>
S jointDampingTorque(double damping, const S& qdot) {
  return -damping * qdot;
}

/// Limit torque plus damping of one coordinate.
template <class S>
S passiveJointTorque(const PassiveLimitParameters& p, double damping, const S& q, const S& qdot) {
  return passiveLimitTorque(p, q) + jointDampingTorque(damping, qdot);
}

/// A file of limit-torque rows keyed by side-free OpenSim coordinate name ("knee_angle", "lumbar_bending").
struct PassiveLimitSet {
  std::string name;
  std::string source;
  std::string path;
  double damping = kDefaultJointDamping;
  std::map<std::string, PassiveLimitParameters> coordinates;

  /// The row for a model coordinate, with any "_r"/"_l" suffix removed; nullptr when the set has none.
  const PassiveLimitParameters* find(const std::string& coordinate) const;
};

/// Loads e.g. models/mtg/passive_limits_predsim.toml; throws crutchgait::UserError naming file, key and
/// value.
PassiveLimitSet loadPassiveLimitSet(const std::string& path);

}  // namespace crutchgait::biomech
