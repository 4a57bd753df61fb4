#include "crutchgait/transcription/taped_function.hpp"

#include <algorithm>
#include <stdexcept>

#include "crutchgait/transcription/coloring.hpp"

namespace crutchgait::transcription {

namespace {

using SizeVector = std::vector<std::size_t>;

/// Conditional skips are a CppAD-sweep optimisation that its graph form (and so CompiledTape) has no
/// operator for (CppAD's debug build asserts on them).
const char* const kOptimizeOptions = "no_conditional_skip";

SparsityPattern patternOf(const CppAD::sparse_rc<SizeVector>& rc) {
  return {rc.nr(), rc.nc(), rc.row(), rc.col()};
}

/// Records, as a new function of `at` (inputs of `source`), the nonzeros of the derivative of `source`
/// with respect to its first `compressed.color.size()` inputs: one multi-direction forward sweep with one
/// constant 0/1 seed per colour, on AD<double>. Operations whose tangent is identically zero are never
/// recorded, so the tape holds only the work the sparsity needs; optimize() then merges common terms.
CppAD::ADFun<double> recordCompressedForward(CppAD::ADFun<double>& source,  // base2ad is not const
                                             const CompressedPattern& compressed,
                                             const std::vector<double>& at, const Eigen::VectorXd& dynamic) {
  CppAD::ADFun<ADScalar, double> af = source.base2ad();
  std::vector<ADScalar> ax(at.begin(), at.end()), adyn(dynamic.data(), dynamic.data() + dynamic.size());
  CppAD::Independent(ax, adyn);
  if (!adyn.empty()) af.new_dynamic(adyn);
  af.Forward(0, ax);
  const std::size_t r = std::max<std::size_t>(compressed.color_count, 1);
  std::vector<ADScalar> seeds(ax.size() * r, ADScalar(0.0));
  for (std::size_t j = 0; j < compressed.color.size(); ++j) seeds[r * j + compressed.color[j]] = 1.0;
  const std::vector<ADScalar> columns = af.Forward(1, r, seeds);  // C(i, c) = columns[r * i + c]
  std::vector<ADScalar> nonzeros(compressed.source_row.size());
  for (std::size_t k = 0; k < nonzeros.size(); ++k)
    nonzeros[k] = columns[r * compressed.source_row[k] + compressed.source_color[k]];
  CppAD::ADFun<double> tape;
  tape.Dependent(ax, nonzeros);
  tape.optimize(kOptimizeOptions);
  return tape;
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
  fun_.optimize(kOptimizeOptions);

  zw_.resize(inputs_ + outputs_);
  dyn_.assign(dynamic.data(), dynamic.data() + dynamic.size());
  values_ = CompiledTape(fun_);
  recordJacobian(z, dynamic);
  recordDerivativesOfGradient(z, dynamic);
}

void TapedFunction::recordJacobian(const Eigen::VectorXd& z, const Eigen::VectorXd& dynamic) {
  const std::size_t n = inputs_;
  CppAD::sparse_rc<SizeVector> identity(n, n, n);
  for (std::size_t k = 0; k < n; ++k) identity.set(k, k, k);
  fun_.for_jac_sparsity(identity, false, false, false, jac_pattern_);
  const CompressedPattern compressed = compressColumns(patternOf(jac_pattern_));
  jacobian_colors_ = compressed.color_count;
  if (compressed.source_row.empty()) return;  // CppAD cannot record a function without outputs
  CppAD::ADFun<double> tape =
      recordCompressedForward(fun_, compressed, std::vector<double>(z.data(), z.data() + n), dynamic);
  jacobian_ = CompiledTape(tape);
}

void TapedFunction::recordDerivativesOfGradient(const Eigen::VectorXd& z, const Eigen::VectorXd& dynamic) {
  // g(z, w) = d(w'f)/dz, recorded by running reverse mode of f on AD<double> (base2ad); the Hessian of w'f
  // is its Jacobian dg/dz, compressed by a star colouring of the (symmetric) Hessian pattern.
  const std::size_t n = inputs_, m = outputs_;
  std::vector<double> zw(n + m, 1.0);  // recorded at unit weights
  std::copy(z.data(), z.data() + n, zw.begin());
  std::vector<ADScalar> azw(zw.begin(), zw.end()), adyn(dynamic.data(), dynamic.data() + dynamic.size());
  CppAD::ADFun<ADScalar, double> af = fun_.base2ad();
  CppAD::Independent(azw, adyn);
  if (dynamics_ > 0) af.new_dynamic(adyn);
  af.Forward(0, std::vector<ADScalar>(azw.begin(), azw.begin() + static_cast<std::ptrdiff_t>(n)));
  const std::vector<ADScalar> gradient =
      af.Reverse(1, std::vector<ADScalar>(azw.begin() + static_cast<std::ptrdiff_t>(n), azw.end()));
  CppAD::ADFun<double> gradient_fun;
  gradient_fun.Dependent(azw, gradient);
  gradient_fun.optimize(kOptimizeOptions);
  gradient_ = CompiledTape(gradient_fun);

  // Pattern: the union of every output's Hessian pattern, valid for any weights.
  std::vector<bool> select_domain(n, true), select_range(m, true);
  fun_.for_hes_sparsity(select_domain, select_range, false, hes_pattern_);
  const CompressedPattern compressed = compressSymmetric(patternOf(hes_pattern_));
  hessian_colors_ = compressed.color_count;
  if (compressed.source_row.empty()) return;  // e.g. a linear endpoint function
  CppAD::ADFun<double> tape = recordCompressedForward(gradient_fun, compressed, zw, dynamic);
  hessian_ = CompiledTape(tape);
}

void TapedFunction::setDynamic(const Eigen::VectorXd& dynamic) {
  if (dynamic.size() != dynamics_)
    throw std::invalid_argument("taped function: " + std::to_string(dynamic.size()) +
                                " dynamic parameters, expected " + std::to_string(dynamics_));
  dyn_.assign(dynamic.data(), dynamic.data() + dynamics_);
}

void TapedFunction::values(const double* z, double* y) {
  values_.evaluate(dynamicValues(), z, y);
}

const double* TapedFunction::packed(const double* z, const double* w) {
  std::copy(z, z + inputs_, zw_.begin());
  std::copy(w, w + outputs_, zw_.begin() + inputs_);
  return zw_.data();
}

void TapedFunction::gradient(const double* z, const double* w, double* grad) {
  gradient_.evaluate(dynamicValues(), packed(z, w), grad);
}

void TapedFunction::jacobian(const double* z, double* values) {
  if (!jac_pattern_.row().empty()) jacobian_.evaluate(dynamicValues(), z, values);
}

void TapedFunction::hessian(const double* z, const double* w, double* values) {
  if (!hes_pattern_.row().empty()) hessian_.evaluate(dynamicValues(), packed(z, w), values);
}

}  // namespace crutchgait::transcription
