#include "crutchgait/multibody/inverse_dynamics_jacobian.hpp"

#include <stdexcept>
#include <string>

#include "crutchgait/ad/cppad.hpp"
#include "crutchgait/multibody/data.hpp"
#include "crutchgait/multibody/inverse_dynamics.hpp"

namespace crutchgait::multibody {

namespace {
using SizeVector = std::vector<size_t>;
using ValueVector = std::vector<double>;
}  // namespace

struct InverseDynamicsJacobian::Tape {
  CppAD::ADFun<double> function;
  CppAD::sparse_rc<SizeVector> pattern;
  CppAD::sparse_rcv<SizeVector, ValueVector> jacobian;  // values at the last evaluation
  CppAD::sparse_jac_work work;
  ValueVector x;
};

namespace {

/// Record tau(q, qd, qdd) once with AD scalars.
CppAD::ADFun<double> recordInverseDynamics(const Model& model) {
  const int n = model.nq();
  std::vector<ADScalar> x(3 * n);
  const Eigen::VectorXd q0 = model.defaultConfiguration();
  for (int i = 0; i < n; ++i) {
    x[i] = q0[i];
    x[n + i] = 0.0;
    x[2 * n + i] = 0.0;
  }
  CppAD::Independent(x);
  VectorX<ADScalar> q(n), qd(n), qdd(n);
  for (int i = 0; i < n; ++i) {
    q[i] = x[i];
    qd[i] = x[n + i];
    qdd[i] = x[2 * n + i];
  }
  Data<ADScalar> data(model);
  const VectorX<ADScalar>& tau = inverseDynamics<ADScalar>(model, data, q, qd, qdd);
  std::vector<ADScalar> y(tau.data(), tau.data() + n);
  CppAD::ADFun<double> f(x, y);
  f.optimize();
  return f;
}

/// Structural Jacobian pattern, from forward propagation of the identity.
CppAD::sparse_rc<SizeVector> jacobianPattern(CppAD::ADFun<double>& f) {
  const size_t n = f.Domain();
  CppAD::sparse_rc<SizeVector> identity(n, n, n);
  for (size_t k = 0; k < n; ++k) identity.set(k, k, k);
  CppAD::sparse_rc<SizeVector> pattern;
  f.for_jac_sparsity(identity, false, false, false, pattern);
  return pattern;
}

void checkSize(const Eigen::Ref<const Eigen::VectorXd>& v, int n, const char* name) {
  if (v.size() != n)
    throw std::invalid_argument(std::string("InverseDynamicsJacobian::evaluate: ") + name + " has " +
                                std::to_string(v.size()) + " entries, expected nq = " + std::to_string(n));
}

}  // namespace

InverseDynamicsJacobian::InverseDynamicsJacobian(const Model& model, JacobianMode mode)
    : tape_(std::make_unique<Tape>()), nq_(model.nq()) {
  Tape& t = *tape_;
  t.function = recordInverseDynamics(model);
  t.pattern = jacobianPattern(t.function);
  t.x.assign(3 * nq_, 0.0);
  for (int i = 0; i < nq_; ++i) t.x[i] = model.defaultConfiguration()[i];

  const SizeVector order = t.pattern.row_major();
  rows_.resize(order.size());
  cols_.resize(order.size());
  CppAD::sparse_rc<SizeVector> sorted(t.pattern.nr(), t.pattern.nc(), order.size());
  for (size_t k = 0; k < order.size(); ++k) {
    rows_[k] = static_cast<int>(t.pattern.row()[order[k]]);
    cols_[k] = static_cast<int>(t.pattern.col()[order[k]]);
    sorted.set(k, rows_[k], cols_[k]);
  }
  t.pattern = sorted;
  values_.setZero(static_cast<Eigen::Index>(order.size()));

  // Colour once (the colouring lives in `work` and is reused). Forward mode propagates all column colours
  // in one multi-direction pass (group size = number of inputs), so the tape is traversed once.
  auto coloursOf = [&](JacobianMode m, CppAD::sparse_jac_work& work) {
    CppAD::sparse_rcv<SizeVector, ValueVector> probe(t.pattern);
    return static_cast<int>(m == JacobianMode::Forward
                                ? t.function.sparse_jac_for(t.x.size(), t.x, probe, t.pattern, "cppad", work)
                                : t.function.sparse_jac_rev(t.x, probe, t.pattern, "cppad", work));
  };
  mode_ = mode == JacobianMode::Automatic ? JacobianMode::Forward : mode;
  colours_ = coloursOf(mode_, t.work);
  t.jacobian = CppAD::sparse_rcv<SizeVector, ValueVector>(t.pattern);
}

InverseDynamicsJacobian::~InverseDynamicsJacobian() = default;
InverseDynamicsJacobian::InverseDynamicsJacobian(InverseDynamicsJacobian&&) noexcept = default;
InverseDynamicsJacobian& InverseDynamicsJacobian::operator=(InverseDynamicsJacobian&&) noexcept = default;

const Eigen::VectorXd& InverseDynamicsJacobian::evaluate(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                         const Eigen::Ref<const Eigen::VectorXd>& qd,
                                                         const Eigen::Ref<const Eigen::VectorXd>& qdd) {
  checkSize(q, nq_, "q");
  checkSize(qd, nq_, "qd");
  checkSize(qdd, nq_, "qdd");
  Tape& t = *tape_;
  for (int i = 0; i < nq_; ++i) {
    t.x[i] = q[i];
    t.x[nq_ + i] = qd[i];
    t.x[2 * nq_ + i] = qdd[i];
  }
  if (mode_ == JacobianMode::Forward)
    t.function.sparse_jac_for(t.x.size(), t.x, t.jacobian, t.pattern, "cppad", t.work);
  else
    t.function.sparse_jac_rev(t.x, t.jacobian, t.pattern, "cppad", t.work);
  const ValueVector& v = t.jacobian.val();
  for (size_t k = 0; k < v.size(); ++k) values_[static_cast<Eigen::Index>(k)] = v[k];
  return values_;
}

void InverseDynamicsJacobian::toDense(Eigen::MatrixXd& jacobian) const {
  jacobian.setZero(nq_, 3 * nq_);
  for (size_t k = 0; k < rows_.size(); ++k)
    jacobian(rows_[k], cols_[k]) = values_[static_cast<Eigen::Index>(k)];
}

}  // namespace crutchgait::multibody
