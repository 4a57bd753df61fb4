#include "crutchgait/transcription/value_tape.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace crutchgait::transcription {

ValueTape::ValueTape(const Recorder& record, const Eigen::VectorXd& z) : inputs_(static_cast<int>(z.size())) {
  std::vector<ADScalar> az(z.data(), z.data() + z.size());
  CppAD::Independent(az);
  const ADVector zv = Eigen::Map<ADVector>(az.data(), inputs_);
  ADVector y;
  try {
    record(zv, y);
  } catch (...) {
    CppAD::AD<double>::abort_recording();
    throw;
  }
  outputs_ = static_cast<int>(y.size());
  std::vector<ADScalar> ay(y.data(), y.data() + outputs_);
  CppAD::ADFun<double> fun(az, ay);
  fun.optimize("no_conditional_skip");  // CompiledTape runs no conditional skips
  tape_ = CompiledTape(fun);
}

void ValueTape::evaluate(const Eigen::VectorXd& z, Eigen::VectorXd& y) {
  if (z.size() != inputs_)
    throw std::invalid_argument("ValueTape: " + std::to_string(z.size()) + " inputs, expected " +
                                std::to_string(inputs_));
  y.resize(outputs_);
  tape_.evaluate(nullptr, z.data(), y.data());
}

}  // namespace crutchgait::transcription
