// Exact derivatives of inverse dynamics: d tau / d(q, qd, qdd) from a CppAD tape of the templated RNEA.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "crutchgait/multibody/model.hpp"

namespace crutchgait::multibody {

/// How the sparse Jacobian is swept: forward mode propagates one direction per column colour, all in a single
/// multi-direction pass over the tape; reverse mode makes one sweep per row colour. Automatic = Forward:
/// on the human models one forward pass is 4-8x faster than the reverse sweeps (benchmarks/bench_multibody),
/// because the floating base couples nearly every row, so reverse needs ~nq sweeps.
enum class JacobianMode { Automatic, Forward, Reverse };

/// The Jacobian of tau = inverseDynamics(q, qd, qdd) (no external forces) with respect to
/// x = (q, qd, qdd), columns in that order. The RNEA is taped once at construction, its sparsity pattern and
/// colouring are computed once, and evaluate() reuses them with a workspace sized at construction. The tape
/// is valid at every state: the RNEA has no value-dependent branches.
///
/// One instance per thread (CppAD evaluation is not re-entrant on one tape). The Model must outlive it.
class InverseDynamicsJacobian {
 public:
  explicit InverseDynamicsJacobian(const Model& model, JacobianMode mode = JacobianMode::Automatic);
  ~InverseDynamicsJacobian();
  InverseDynamicsJacobian(InverseDynamicsJacobian&&) noexcept;
  InverseDynamicsJacobian& operator=(InverseDynamicsJacobian&&) noexcept;

  int nq() const { return nq_; }
  int numInputs() const { return 3 * nq_; }
  int nonZeros() const { return static_cast<int>(rows_.size()); }
  /// Structural non-zeros: row (tau index) and column (index into x) of each value, row-major order.
  const std::vector<int>& rows() const { return rows_; }
  const std::vector<int>& cols() const { return cols_; }
  /// Mode in use (never Automatic) and its number of colours: forward directions (one pass) or reverse
  /// sweeps.
  JacobianMode mode() const { return mode_; }
  int colours() const { return colours_; }

  /// Evaluate the Jacobian at (q, qd, qdd); the values, aligned with rows()/cols(), are returned.
  /// Throws std::invalid_argument naming the argument if a vector does not have nq() entries.
  const Eigen::VectorXd& evaluate(const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const Eigen::Ref<const Eigen::VectorXd>& qd,
                                  const Eigen::Ref<const Eigen::VectorXd>& qdd);
  const Eigen::VectorXd& values() const { return values_; }

  /// The last evaluated Jacobian as a dense nq x 3nq matrix (resized if needed).
  void toDense(Eigen::MatrixXd& jacobian) const;

 private:
  struct Tape;  // CppAD objects, kept out of this header
  std::unique_ptr<Tape> tape_;
  int nq_ = 0;
  JacobianMode mode_ = JacobianMode::Forward;
  int colours_ = 0;
  std::vector<int> rows_, cols_;
  Eigen::VectorXd values_;
};

}  // namespace crutchgait::multibody
