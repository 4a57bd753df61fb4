// The physics of a gait problem at any state, in double precision, for users who check a result without
// rewriting the model: the contact laws' forces at (q, q') and the model's state derivative with forward
// dynamics under those forces (physical_dynamics.hpp).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "crutchgait/gait/problem.hpp"
#include "crutchgait/nlp/interval_error.hpp"

namespace crutchgait::gait {

class GaitPhysics {
 public:
  explicit GaitPhysics(std::unique_ptr<GaitProblem> problem);
  /// The problem of a result folder's configuration (its `config.toml`).
  static GaitPhysics ofFolder(const std::string& folder);

  const GaitProblem& problem() const { return *problem_; }
  std::vector<std::string> stateNames() const;
  std::vector<std::string> controlNames() const;
  std::vector<std::string> contactNames() const;

  /// x' = f(x, u): q' = q', q'' from the forward dynamics with the contact laws, the other states as
  /// declared. Throws std::invalid_argument for vectors of the wrong size.
  Eigen::VectorXd stateDerivative(const Eigen::VectorXd& x, const Eigen::VectorXd& u);
  /// Per contact (rows, in contactNames() order) the laws' resultant force [N] in ground axes at (q, q').
  Eigen::MatrixXd contactForces(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;

 private:
  std::unique_ptr<GaitProblem> problem_;
  nlp::StateDerivative dynamics_;  ///< taped at the first call
};

}  // namespace crutchgait::gait
