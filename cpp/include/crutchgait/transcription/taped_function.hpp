// A function y = f(z; dynamic) recorded once on a CppAD tape, with its Jacobian and Hessian sparsity found
// once; values, sparse Jacobian and sparse Hessian of w'y are then evaluated from tapes at any point.
// The gradient and the sparse derivatives are themselves recorded once as straight-line tapes (sparse
// derivatives as compressed forward sweeps with constant seeds, so every operation on a zero derivative is
// left out), and every tape is evaluated by a CompiledTape: one sweep gives all values or all nonzeros.
// `dynamic` are CppAD dynamic parameters (per-node constant data): changed with setDynamic, no re-taping.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "crutchgait/ad/cppad.hpp"
#include "crutchgait/transcription/compiled_tape.hpp"

namespace crutchgait::transcription {

class TapedFunction {
 public:
  using ADVector = Eigen::Matrix<ADScalar, Eigen::Dynamic, 1>;
  using Recorder = std::function<void(const ADVector& z, const ADVector& dynamic, ADVector& y)>;

  TapedFunction() = default;
  /// Records `record` at the point (z, dynamic); `outputs` is the size of y.
  TapedFunction(const Recorder& record, const Eigen::VectorXd& z, const Eigen::VectorXd& dynamic,
                int outputs);

  int inputs() const { return inputs_; }
  int outputs() const { return outputs_; }
  int dynamics() const { return dynamics_; }

  /// Sets the dynamic parameters every following evaluation (values and derivatives) uses.
  void setDynamic(const Eigen::VectorXd& dynamic);
  /// y = f(z).
  void values(const double* z, double* y);
  /// grad = w' df/dz at z.
  void gradient(const double* z, const double* w, double* grad);
  /// Jacobian values at z in the order of jacobianRows()/jacobianCols().
  void jacobian(const double* z, double* values);
  /// Values of the Hessian of w'f at z, full symmetric pattern, in the order of hessianRows()/Cols().
  void hessian(const double* z, const double* w, double* values);

  const std::vector<std::size_t>& jacobianRows() const { return jac_pattern_.row(); }
  const std::vector<std::size_t>& jacobianCols() const { return jac_pattern_.col(); }
  const std::vector<std::size_t>& hessianRows() const { return hes_pattern_.row(); }
  const std::vector<std::size_t>& hessianCols() const { return hes_pattern_.col(); }
  std::size_t tapeSize() const { return values_.operations(); }
  std::size_t jacobianTapeSize() const { return jacobian_.operations(); }
  std::size_t hessianTapeSize() const { return hessian_.operations(); }
  /// Forward directions compressed into each derivative tape (colours of the Jacobian / Hessian).
  std::size_t jacobianColors() const { return jacobian_colors_; }
  std::size_t hessianColors() const { return hessian_colors_; }
  /// The recorded function f (e.g. for CppAD's to_json; not const there, hence the cast).
  CppAD::ADFun<double>& recording() const { return const_cast<CppAD::ADFun<double>&>(fun_); }

 private:
  using SizeVector = std::vector<std::size_t>;
  using ValueVector = std::vector<double>;
  int inputs_ = 0, outputs_ = 0, dynamics_ = 0;
  CppAD::ADFun<double> fun_;
  CppAD::sparse_rc<SizeVector> jac_pattern_, hes_pattern_;
  /// f at z; w'df/dz at (z, w); Jacobian nonzeros at z; Hessian nonzeros of w'f at (z, w).
  CompiledTape values_, gradient_, jacobian_, hessian_;
  std::size_t jacobian_colors_ = 0, hessian_colors_ = 0;
  ValueVector zw_, dyn_;

  void recordJacobian(const Eigen::VectorXd& z, const Eigen::VectorXd& dynamic);
  void recordDerivativesOfGradient(const Eigen::VectorXd& z, const Eigen::VectorXd& dynamic);
  const double* dynamicValues() const { return dyn_.data(); }
  /// (z, w) as one input vector of the gradient and Hessian tapes.
  const double* packed(const double* z, const double* w);
};

}  // namespace crutchgait::transcription
