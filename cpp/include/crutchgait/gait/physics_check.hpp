// One physics check of a result, and the time a joint spends at its range limit: what a result carries
// besides its trajectories (computed by physicsChecks, physics_checks.hpp).
#pragma once

#include <string>

namespace crutchgait::gait {

struct PhysicsCheck {
  std::string name;     ///< e.g. "vertical_grf_balance", "stance_sliding:foot_l"
  std::string meaning;  ///< one line for people
  double value = 0.0;   ///< the measured deviation (>= 0)
  double limit = 0.0;   ///< passes when value <= limit
  std::string unit;
  bool passed() const { return value <= limit; }
};

/// The share of the cycle a coordinate spends within a margin of its lower or upper bound.
struct JointLimitTime {
  std::string coordinate;
  double lower = 0.0, upper = 0.0;        ///< its bounds in the problem [rad]
  double at_lower = 0.0, at_upper = 0.0;  ///< fractions of the cycle duration, in [0, 1]
  double fraction() const { return at_lower + at_upper; }
};

}  // namespace crutchgait::gait
