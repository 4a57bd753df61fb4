// The physics every converged crutch-gait solution must obey, checked on every written sample of its
// result: over the periodic cycle the ground carries the weight of body plus crutches and no net horizontal
// force, no contact pulls on the ground (adhesion), crutch forces act along the crutch axis and push,
// loaded feet and crutch tips do not slide, every foot and crutch tip advances one stride, inverse dynamics
// equals the actuators, and the residual actuators stay inside their bounds. A result is a success only
// when the solver converged and all of them pass. The time each joint spends at its range limit is
// reported, with a warning above a share of the cycle. Written into every result.json.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "crutchgait/gait/result.hpp"

namespace crutchgait::gait {

/// Tolerances of the checks (defaults: the force balance within 1 % of body weight; docs/gait.md).
struct PhysicsTolerances {
  double force_balance_bw = 0.01;       ///< mean vertical / horizontal GRF imbalance [body weights]
  double crutch_off_axis = 1e-6;        ///< |f x axis| / (1 N + |f|)
  double crutch_pull_n = 1e-6;          ///< largest pulling (negative axial) crutch force [N]
  double stance_slip_m = 0.02;          ///< slip distance of a loaded contact over the cycle [m]
  double stance_load_bw = 0.05;         ///< a contact is in stance above this vertical force [body weights]
  double torque_gap_nm = 1e-3;          ///< |tau_ID - tau_actuator| at the collocation points [N m]
  double residual_bound_excess = 1e-3;  ///< residual beyond its bound [N or N m]
  double adhesion_n = 1.0;              ///< largest pulling vertical force of a foot or crutch [N]
  double stride_advance_m = 1e-3;       ///< |advance - stride| of a foot or crutch tip over the cycle [m]
  double joint_limit_margin_rad = M_PI / 180.0;  ///< "at a limit": within 1 degree of a bound
  double joint_limit_warning_fraction = 0.2;     ///< warn above 20 % of the cycle at a limit
};

/// All checks on a result with trajectories (an empty list when the result has none).
std::vector<PhysicsCheck> physicsChecks(const GaitResult& result, const PhysicsTolerances& tolerances = {});

/// Time at the range limits of every actuated rotational coordinate (bounds from result.coordinate_bounds).
std::vector<JointLimitTime> jointLimitTimes(const GaitResult& result,
                                            const PhysicsTolerances& tolerances = {});

/// Fills result.physics_checks, result.joint_limits and the joint-limit warnings of result.warnings.
void assessPhysics(GaitResult& result, const PhysicsTolerances& tolerances = {});

/// Mean over the cycle of a quantity sampled at `time` (trapezoid rule); the plain mean when the samples
/// span no time.
double cycleMean(const Eigen::VectorXd& time, const Eigen::VectorXd& v);

/// "all 9 physics checks passed" or the failed ones, one per line.
std::string physicsSummary(const std::vector<PhysicsCheck>& checks);

}  // namespace crutchgait::gait
