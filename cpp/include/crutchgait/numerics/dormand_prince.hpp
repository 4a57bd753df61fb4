// An explicit Runge–Kutta integrator with error control: the Dormand–Prince 5(4) pair (Dormand & Prince
// 1980; Hairer, Nørsett & Wanner, Solving ODEs I, 2nd ed., Table II.5.2), local extrapolation, a PI step
// controller. It checks a solution against its model (mesh error estimates, replays), so it favours
// accuracy and plain code over speed; stiff contact makes it take small steps, never wrong ones.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

namespace crutchgait::numerics {

/// dy/dt = f(t, y), written into `dydt` (pre-sized to y).
using OdeFunction = std::function<void(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt)>;

struct OdeOptions {
  double relative_tolerance = 1e-9;
  double absolute_tolerance = 1e-10;
  int max_steps = 200000;  ///< accepted plus rejected steps over the whole call
};

struct OdeStatistics {
  int steps = 0;     ///< accepted
  int rejected = 0;  ///< rejected by the error test
  int evaluations = 0;
  std::string failure;  ///< empty when every output time was reached
  bool completed() const { return failure.empty(); }
};

/// Integrates from (t0, y0) and returns y at each of `outputs` (non-decreasing, >= t0) as columns; the steps
/// land exactly on the output times. On a failure (step limit, step size underflow, a non-finite
/// derivative) the columns not reached are NaN and `statistics.failure` says why.
Eigen::MatrixXd integrate(const OdeFunction& f, double t0, const Eigen::VectorXd& y0,
                          const std::vector<double>& outputs, const OdeOptions& options,
                          OdeStatistics& statistics);

}  // namespace crutchgait::numerics
