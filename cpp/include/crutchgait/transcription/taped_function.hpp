// A function y = f(z; dynamic) recorded once on a CppAD tape, with its Jacobian and Hessian sparsity found
// once; values, sparse Jacobian and sparse Hessian of w'y are then evaluated from the tape at any point.
// `dynamic` are CppAD dynamic parameters (per-node constant data): changed with setDynamic, no re-taping.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "crutchgait/ad/cppad.hpp"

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

  /// Sets the dynamic parameters of the function and of its gradient tape.
  void setDynamic(const Eigen::VectorXd& dynamic);
  /// y = f(z); leaves the tape at z for reverseGradient.
  void values(const double* z, double* y);
  /// grad = w' dy/dz at the point of the last `values` call.
  void reverseGradient(const double* w, double* grad);
  /// Jacobian values at z in the order of jacobianRows()/jacobianCols().
  void jacobian(const double* z, double* values);
  /// Values of the Hessian of w'f at z, full symmetric pattern, in the order of hessianRows()/Cols().
  void hessian(const double* z, const double* w, double* values);

  const std::vector<std::size_t>& jacobianRows() const { return jac_subset_.row(); }
  const std::vector<std::size_t>& jacobianCols() const { return jac_subset_.col(); }
  const std::vector<std::size_t>& hessianRows() const { return hes_subset_.row(); }
  const std::vector<std::size_t>& hessianCols() const { return hes_subset_.col(); }
  std::size_t tapeSize() const { return fun_.size_op(); }
  std::size_t gradientTapeSize() const { return gradient_fun_.size_op(); }
  /// The recorded function (e.g. for CppAD's to_json, which lives in cppad_lib: not linked here).
  CppAD::ADFun<double>& recording() const { return const_cast<CppAD::ADFun<double>&>(fun_); }

 private:
  using SizeVector = std::vector<std::size_t>;
  using ValueVector = std::vector<double>;
  int inputs_ = 0, outputs_ = 0, dynamics_ = 0;
  CppAD::ADFun<double> fun_;
  CppAD::sparse_rc<SizeVector> jac_pattern_, hes_pattern_;
  CppAD::sparse_rcv<SizeVector, ValueVector> jac_subset_, hes_subset_;
  CppAD::sparse_jac_work jac_work_;
  CppAD::sparse_jac_work hes_work_;
  CppAD::ADFun<double> gradient_fun_;  ///< g(z, w) = d(w'f)/dz; Hessian = dg/dz
  ValueVector z_, w_, zw_, y_, dyn_;
  bool gradient_dynamic_current_ = true;

  void findJacobianSparsity();
  void recordGradient(const Eigen::VectorXd& z, const Eigen::VectorXd& dynamic);
};

}  // namespace crutchgait::transcription
