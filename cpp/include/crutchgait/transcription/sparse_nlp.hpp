// A nonlinear program  min f(x)  s.t.  g_l <= g(x) <= g_u,  x_l <= x <= x_u  with exact sparse first
// derivatives and the lower triangle of the Hessian of the Lagrangian sigma f + lambda' g. Named variables
// and constraints; scaling factors (multipliers, scaled = factor * unscaled). The solver adapter (nlp layer)
// and the derivative checker work on this interface only.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace crutchgait::transcription {

class SparseNlp {
 public:
  virtual ~SparseNlp() = default;

  virtual int variableCount() const = 0;
  virtual int constraintCount() const = 0;
  virtual const Eigen::VectorXd& variableLower() const = 0;
  virtual const Eigen::VectorXd& variableUpper() const = 0;
  virtual const Eigen::VectorXd& constraintLower() const = 0;
  virtual const Eigen::VectorXd& constraintUpper() const = 0;
  virtual const Eigen::VectorXd& initialPoint() const = 0;

  virtual double objective(const double* x) = 0;
  virtual void objectiveGradient(const double* x, double* gradient) = 0;
  virtual void constraints(const double* x, double* g) = 0;
  /// Jacobian structure: unique (row, column) pairs.
  virtual const std::vector<int>& jacobianRows() const = 0;
  virtual const std::vector<int>& jacobianCols() const = 0;
  virtual void jacobianValues(const double* x, double* values) = 0;
  /// Hessian of the Lagrangian, lower triangle (row >= column), unique pairs.
  virtual const std::vector<int>& hessianRows() const = 0;
  virtual const std::vector<int>& hessianCols() const = 0;
  virtual void hessianValues(const double* x, double objective_factor, const double* lambda,
                             double* values) = 0;

  virtual std::string variableName(int i) const { return "x[" + std::to_string(i) + "]"; }
  virtual std::string constraintName(int i) const { return "g[" + std::to_string(i) + "]"; }

  /// Scaling multipliers (empty = no scaling requested).
  virtual Eigen::VectorXd variableScaling() const { return {}; }
  virtual Eigen::VectorXd constraintScaling() const { return {}; }
  virtual double objectiveScaling() const { return 1.0; }
};

}  // namespace crutchgait::transcription
