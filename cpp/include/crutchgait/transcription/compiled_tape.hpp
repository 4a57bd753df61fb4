// A CppAD tape translated once into a flat instruction list and evaluated by a small interpreter.
// CppAD's own zero-order sweep costs about 8 ns per operation on this machine; the derivative tapes of
// the gait problem are straight-line code of 10^4..10^5 operations per node, so the sweep itself is the NLP
// evaluation time. The interpreter schedules the operations by level (an operation's level is one more
// than its deepest argument's) and, within a level, by kind: each (level, kind) group is one tight loop,
// so there is no per-operation branch to mispredict, and results are stored in execution order. It computes
// the values of CppAD's graph form of the tape, the same operations with the same libm calls as CppAD's
// sweep. Last-bit differences are possible where the graph regroups an optimized cumulative sum. One
// object holds the registers of its evaluation, so an object is not re-entrant (one per thread).
#pragma once

#include <cstdint>
#include <vector>

#include "crutchgait/ad/cppad.hpp"

namespace crutchgait::transcription {

class CompiledTape {
 public:
  CompiledTape() = default;
  /// Translates `f` (through CppAD's graph representation). Throws std::invalid_argument naming the
  /// operation if the tape holds one the interpreter does not run (atomic or discrete functions, print),
  /// or if the graph refers to a value CppAD could not express (VecAD loads). Precondition: `f` was not
  /// optimized with conditional skips (optimize("no_conditional_skip")): CppAD's graph writer misreads
  /// the operators after a skip.
  explicit CompiledTape(CppAD::ADFun<double>& f);

  std::size_t inputs() const { return inputs_; }
  std::size_t outputs() const { return outputs_.size(); }
  std::size_t dynamics() const { return dynamics_; }
  std::size_t operations() const { return operations_; }

  /// y = f(x; dynamic); `dynamic` may be null when the tape has no dynamic parameters.
  void evaluate(const double* dynamic, const double* x, double* y);

 private:
  /// Operations [begin, end) of one kind: operation k writes register first_result_ + k.
  struct Group {
    std::uint8_t op;
    std::uint32_t begin, end;
  };
  std::size_t inputs_ = 0, dynamics_ = 0, operations_ = 0;
  std::vector<Group> groups_;
  /// Argument registers of operation k: a_[k], b_[k] (and c_[k], d_[k] for a conditional expression's
  /// if-true and if-false values); a sum adds the registers sum_terms_[c_[k] .. c_[k] + d_[k]).
  std::vector<std::uint32_t> a_, b_, c_, d_, sum_terms_, outputs_;
  std::uint32_t first_result_ = 0;
  std::vector<double> registers_;  ///< 0 unused, dynamics, inputs, constants, results
};

}  // namespace crutchgait::transcription
