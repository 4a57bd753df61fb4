// The physics every converged crutch-gait solution must obey, checked on its result: over the periodic
// cycle the ground carries the weight of body plus crutches and no net horizontal force, crutch forces act
// along the crutch axis and push, loaded feet and crutch tips do not slide, inverse dynamics equals the
// actuators, and the residual actuators stay inside their bounds. Written into every result.json.
#pragma once

#include <string>
#include <vector>

#include "crutchgait/gait/result.hpp"

namespace crutchgait::gait {

struct PhysicsCheck {
  std::string name;     ///< e.g. "vertical_grf_balance", "stance_sliding:foot_l"
  std::string meaning;  ///< one line for people
  double value = 0.0;   ///< the measured deviation (>= 0)
  double limit = 0.0;   ///< passes when value <= limit
  std::string unit;
  bool passed() const { return value <= limit; }
};

/// Tolerances of the checks (defaults: the force balance within 1 % of body weight; docs/gait.md).
struct PhysicsTolerances {
  double force_balance_bw = 0.01;       ///< mean vertical / horizontal GRF imbalance [body weights]
  double crutch_off_axis = 1e-6;        ///< |f x axis| / (1 N + |f|)
  double crutch_pull_n = 1e-6;          ///< largest pulling (negative axial) crutch force [N]
  double stance_slip_m = 0.02;          ///< slip distance of a loaded contact over the cycle [m]
  double stance_load_bw = 0.05;         ///< a contact is in stance above this vertical force [body weights]
  double torque_gap_nm = 1e-3;          ///< |tau_ID - tau_actuator| at the collocation points [N m]
  double residual_bound_excess = 1e-3;  ///< residual beyond its bound [N or N m]
};

/// All checks on a result with trajectories (an empty list when the result has none).
std::vector<PhysicsCheck> physicsChecks(const GaitResult& result, const PhysicsTolerances& tolerances = {});

/// "all 9 physics checks passed" or the failed ones, one per line.
std::string physicsSummary(const std::vector<PhysicsCheck>& checks);

}  // namespace crutchgait::gait
