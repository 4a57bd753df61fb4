// A function y = f(z) recorded once on a CppAD tape and evaluated for its values only (no derivative
// tapes): for checks that evaluate a model many times in double precision, such as integrating it.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "crutchgait/ad/cppad.hpp"
#include "crutchgait/transcription/compiled_tape.hpp"

namespace crutchgait::transcription {

class ValueTape {
 public:
  using ADVector = Eigen::Matrix<ADScalar, Eigen::Dynamic, 1>;
  using Recorder = std::function<void(const ADVector& z, ADVector& y)>;

  /// Records `record` at `z` (branch-free code: the tape holds the operations taken at `z`).
  ValueTape(const Recorder& record, const Eigen::VectorXd& z);

  int inputs() const { return inputs_; }
  int outputs() const { return outputs_; }
  /// y = f(z); `y` is resized.
  void evaluate(const Eigen::VectorXd& z, Eigen::VectorXd& y);

 private:
  int inputs_ = 0, outputs_ = 0;
  CompiledTape tape_;
};

}  // namespace crutchgait::transcription
