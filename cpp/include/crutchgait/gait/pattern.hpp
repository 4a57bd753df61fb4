// A crutch-gait pattern: its contact schedule (when each foot and each crutch swings), its own bounds and
// constraints, its guess hints and its static weight split. One file each in cpp/src/gait/patterns; the
// registry (patterns/registry.cpp) lists them, and the choice table of pattern names is made from it.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "crutchgait/gait/choices.hpp"
#include "crutchgait/gait/schedule.hpp"
#include "crutchgait/multibody/model.hpp"
#include "crutchgait/ocp/problem.hpp"

namespace crutchgait::gait {

class GaitProblem;

class GaitPattern {
 public:
  virtual ~GaitPattern() = default;
  virtual Pattern id() const = 0;
  virtual std::string name() const = 0;  ///< as written in configuration files
  virtual std::string description() const = 0;

  virtual ContactSchedule schedule(Side injured) const = 0;
  /// Windows of the pattern's own constraints that need mesh breaks at their edges.
  virtual std::vector<Window> meshWindows() const { return {}; }
  /// The pattern's range of a coordinate, replacing the model's (e.g. the injured leg held forward).
  virtual void coordinateBounds(const std::string& /*coordinate*/, Side /*injured*/,
                                ocp::Bounds& /*b*/) const {}
  /// The pattern's own path constraints, node bounds and endpoint constraints, added to a problem whose
  /// variables, generic constraints and periodicity are declared.
  virtual void addConstraints(GaitProblem& /*problem*/) const {}
  /// Guess hint: the reference pose the parametric guess starts its inverse kinematics from.
  virtual void guessPose(const multibody::Model& /*model*/, Side /*injured*/,
                         Eigen::VectorXd& /*pose*/) const {}
  /// The weight each contact carries at normalized time s in the guess, in contact order [N]: the
  /// injured foot its share of the weight-bearing limits while in stance, the rest shared by the other
  /// contacts in stance (each crutch half as much as a foot), with smooth transfers at landing and lift-off.
  virtual Eigen::VectorXd staticWeightSplit(const GaitProblem& problem, double s) const;
};

/// Every pattern, in documentation order.
const std::vector<const GaitPattern*>& registeredPatterns();
/// The pattern of a value (throws std::logic_error for a value outside the table).
const GaitPattern& patternOf(Pattern id);

}  // namespace crutchgait::gait
