#include "crutchgait/transcription/taped_function.hpp"

#include <algorithm>
#include <stdexcept>

namespace crutchgait::transcription {

namespace {

/// Directions per forward sweep of a sparse Jacobian: all at once while the sweep's Taylor coefficients
/// (operations x directions x 8 bytes) fit in a few MB of cache. Larger sweeps became memory-bound: the 3D
/// Hessian took 1447 ms per evaluation with all 169 directions at once, 529 ms with 32 per sweep.
std::size_t directionsPerSweep(std::size_t operations, std::size_t inputs) {
  constexpr std::size_t kCacheBytes = 4u << 20;
  const std::size_t fitting = kCacheBytes / (8 * std::max<std::size_t>(operations, 1));
  return std::clamp<std::size_t>(fitting, 8, std::max<std::size_t>(inputs, 1));
}

}  // namespace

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

  findJacobianSparsity();
  recordGradient(z, dynamic);
  z_.resize(inputs_);
  w_.resize(outputs_);
  zw_.resize(inputs_ + outputs_);
  dyn_.resize(dynamics_);
}

void TapedFunction::findJacobianSparsity() {
  // Forward mode always: CppAD evaluates all colours of a forward sparse Jacobian in one multi-direction
  // sweep, which measured ~10x faster than one reverse sweep per colour on the gait tapes.
  const std::size_t n = inputs_;
  CppAD::sparse_rc<SizeVector> identity(n, n, n);
  for (std::size_t k = 0; k < n; ++k) identity.set(k, k, k);
  fun_.for_jac_sparsity(identity, false, false, false, jac_pattern_);
  jac_subset_ = CppAD::sparse_rcv<SizeVector, ValueVector>(jac_pattern_);
}

void TapedFunction::recordGradient(const Eigen::VectorXd& z, const Eigen::VectorXd& dynamic) {
  // g(z, w) = d(w'f)/dz, recorded by running reverse mode of f on AD<double> (base2ad). The Hessian of w'f
  // is then the sparse Jacobian dg/dz, again one multi-direction forward sweep, instead of CppAD's
  // sparse_hes (a forward and a second-order reverse sweep per colour).
  const std::size_t n = inputs_, m = outputs_;
  std::vector<ADScalar> azw(n + m, ADScalar(1.0)), adyn(dynamic.data(), dynamic.data() + dynamic.size());
  for (std::size_t k = 0; k < n; ++k) azw[k] = z[static_cast<Eigen::Index>(k)];
  CppAD::ADFun<ADScalar, double> af = fun_.base2ad();
  CppAD::Independent(azw, adyn);
  if (dynamics_ > 0) af.new_dynamic(adyn);
  af.Forward(0, std::vector<ADScalar>(azw.begin(), azw.begin() + static_cast<std::ptrdiff_t>(n)));
  const std::vector<ADScalar> gradient =
      af.Reverse(1, std::vector<ADScalar>(azw.begin() + static_cast<std::ptrdiff_t>(n), azw.end()));
  gradient_fun_.Dependent(azw, gradient);
  gradient_fun_.optimize();

  // Pattern: the union of every output's Hessian pattern (valid for any weights), as a Jacobian of g in
  // its z columns.
  std::vector<bool> select_domain(n, true), select_range(m, true);
  CppAD::sparse_rc<SizeVector> pattern;
  fun_.for_hes_sparsity(select_domain, select_range, false, pattern);
  hes_pattern_.resize(n, n + m, pattern.nnz());
  for (std::size_t k = 0; k < pattern.nnz(); ++k) hes_pattern_.set(k, pattern.row()[k], pattern.col()[k]);
  hes_subset_ = CppAD::sparse_rcv<SizeVector, ValueVector>(hes_pattern_);
}

void TapedFunction::setDynamic(const Eigen::VectorXd& dynamic) {
  if (dynamic.size() != dynamics_)
    throw std::invalid_argument("taped function: " + std::to_string(dynamic.size()) +
                                " dynamic parameters, expected " + std::to_string(dynamics_));
  if (dynamics_ == 0) return;
  for (int i = 0; i < dynamics_; ++i) dyn_[i] = dynamic[i];
  fun_.new_dynamic(dyn_);
  gradient_dynamic_current_ = false;  // updated when a Hessian needs it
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
  fun_.sparse_jac_for(directionsPerSweep(fun_.size_op(), inputs_), z_, jac_subset_, jac_pattern_, "cppad",
                      jac_work_);
  std::copy(jac_subset_.val().begin(), jac_subset_.val().end(), values);
}

void TapedFunction::hessian(const double* z, const double* w, double* values) {
  if (hes_subset_.nnz() == 0) return;
  if (!gradient_dynamic_current_) {
    gradient_fun_.new_dynamic(dyn_);
    gradient_dynamic_current_ = true;
  }
  std::copy(z, z + inputs_, zw_.begin());
  std::copy(w, w + outputs_, zw_.begin() + inputs_);
  gradient_fun_.sparse_jac_for(directionsPerSweep(gradient_fun_.size_op(), inputs_), zw_, hes_subset_,
                               hes_pattern_, "cppad", hes_work_);
  std::copy(hes_subset_.val().begin(), hes_subset_.val().end(), values);
}

}  // namespace crutchgait::transcription
