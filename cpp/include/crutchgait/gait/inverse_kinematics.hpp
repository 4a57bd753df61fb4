// Inverse kinematics of named points: a few coordinates moved so that points reach world targets
// (damped Gauss-Newton on exact Jacobians from a CppAD tape of the point positions). Used to build
// kinematically consistent initial guesses and to preprocess motion files.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "crutchgait/multibody/model.hpp"

namespace crutchgait::gait {

struct PointTarget {
  int point;                        ///< model point index
  Eigen::Vector3d target;           ///< world position
  Eigen::Vector3d weight{1, 1, 1};  ///< per axis; 0 leaves that axis free
};

class PointInverseKinematics {
 public:
  explicit PointInverseKinematics(const multibody::Model& model);
  ~PointInverseKinematics();
  PointInverseKinematics(const PointInverseKinematics&) = delete;
  PointInverseKinematics& operator=(const PointInverseKinematics&) = delete;

  /// Moves the coordinates `free` of q (within their ranges) to reach the targets; the other coordinates
  /// stay. `regularization` pulls the free coordinates gently toward their values in `reference`. Returns the
  /// remaining weighted error norm [m].
  double solve(Eigen::VectorXd& q, const std::vector<int>& free, const std::vector<PointTarget>& targets,
               const Eigen::VectorXd& reference, double regularization = 1e-3, int iterations = 50) const;

  /// World position of a point at q.
  Eigen::Vector3d position(const Eigen::VectorXd& q, int point) const;

 private:
  struct Tape;
  const multibody::Model& model_;
  std::unique_ptr<Tape> tape_;
};

}  // namespace crutchgait::gait
