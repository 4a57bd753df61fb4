#include "crutchgait/transcription/taped_function.hpp"

#include <stdexcept>

namespace crutchgait::transcription {

TapedFunction::TapedFunction(const Recorder& record, const Eigen::VectorXd& z, const Eigen::VectorXd& dynamic,
                             int outputs)
    : inputs_(static_cast<int>(z.size())), outputs_(outputs), dynamics_(static_cast<int>(dynamic.size())) {
  std::vector<ADScalar> az(z.data(), z.data() + z.size()),
      adyn(dynamic.data(), dynamic.data() + dynamic.size());
  CppAD::Independent(az, adyn);
  ADVector zv = Eigen::Map<ADVector>(az.data(), inputs_);
  ADVector dv = Eigen::Map<ADVector>(adyn.data(), dynamics_);
  ADVector y(outputs);
  try {
    record(zv, dv, y);
  } catch (...) {
    CppAD::AD<double>::abort_recording();
    throw;
  }
  if (y.size() != outputs) {
    CppAD::AD<double>::abort_recording();
    throw std::logic_error("taped function wrote " + std::to_string(y.size()) + " outputs, expected " +
                           std::to_string(outputs));
  }
  std::vector<ADScalar> ay(y.data(), y.data() + outputs);
  fun_.Dependent(az, ay);
  fun_.optimize();

  // Jacobian sparsity (all outputs), then the Hessian sparsity of the sum of all outputs (the union of
  // every output's Hessian pattern, valid for any weights).
  const std::size_t n = inputs_, m = outputs_;
  forward_mode_ = n <= m;
  CppAD::sparse_rc<SizeVector> identity;
  if (forward_mode_) {
    identity.resize(n, n, n);
    for (std::size_t k = 0; k < n; ++k) identity.set(k, k, k);
    fun_.for_jac_sparsity(identity, false, false, false, jac_pattern_);
  } else {
    identity.resize(m, m, m);
    for (std::size_t k = 0; k < m; ++k) identity.set(k, k, k);
    fun_.rev_jac_sparsity(identity, false, false, false, jac_pattern_);
  }
  jac_subset_ = CppAD::sparse_rcv<SizeVector, ValueVector>(jac_pattern_);
  std::vector<bool> select_domain(n, true), select_range(m, true);
  fun_.for_hes_sparsity(select_domain, select_range, false, hes_pattern_);
  hes_subset_ = CppAD::sparse_rcv<SizeVector, ValueVector>(hes_pattern_);
  z_.resize(n);
  w_.resize(m);
  dyn_.resize(dynamics_);
}

void TapedFunction::setDynamic(const Eigen::VectorXd& dynamic) {
  if (dynamic.size() != dynamics_)
    throw std::invalid_argument("taped function: " + std::to_string(dynamic.size()) +
                                " dynamic parameters, expected " + std::to_string(dynamics_));
  if (dynamics_ == 0) return;
  for (int i = 0; i < dynamics_; ++i) dyn_[i] = dynamic[i];
  fun_.new_dynamic(dyn_);
}

void TapedFunction::values(const double* z, double* y) {
  z_.assign(z, z + inputs_);
  y_ = fun_.Forward(0, z_);
  std::copy(y_.begin(), y_.end(), y);
}

void TapedFunction::reverseGradient(const double* w, double* grad) {
  w_.assign(w, w + outputs_);
  const ValueVector g = fun_.Reverse(1, w_);
  std::copy(g.begin(), g.end(), grad);
}

void TapedFunction::jacobian(const double* z, double* values) {
  z_.assign(z, z + inputs_);
  if (jac_subset_.nnz() == 0) return;
  if (forward_mode_)
    fun_.sparse_jac_for(inputs_, z_, jac_subset_, jac_pattern_, "cppad", jac_work_);
  else
    fun_.sparse_jac_rev(z_, jac_subset_, jac_pattern_, "cppad", jac_work_);
  std::copy(jac_subset_.val().begin(), jac_subset_.val().end(), values);
}

void TapedFunction::hessian(const double* z, const double* w, double* values) {
  if (hes_subset_.nnz() == 0) return;
  z_.assign(z, z + inputs_);
  w_.assign(w, w + outputs_);
  fun_.sparse_hes(z_, w_, hes_subset_, hes_pattern_, "cppad.symmetric", hes_work_);
  std::copy(hes_subset_.val().begin(), hes_subset_.val().end(), values);
}

}  // namespace crutchgait::transcription
