#include "crutchgait/gait/inverse_kinematics.hpp"

#include <Eigen/Cholesky>

#include "crutchgait/ad/cppad.hpp"
#include "crutchgait/multibody/kinematics.hpp"

namespace crutchgait::gait {

/// q -> positions of all named points, taped once.
struct PointInverseKinematics::Tape {
  CppAD::ADFun<double> positions;
};

PointInverseKinematics::PointInverseKinematics(const multibody::Model& model)
    : model_(model), tape_(std::make_unique<Tape>()) {
  const int np = static_cast<int>(model.points().size());
  std::vector<ADScalar> q(model.nq());
  for (int i = 0; i < model.nq(); ++i) q[i] = model.defaultConfiguration()[i];
  CppAD::Independent(q);
  multibody::Data<ADScalar> data(model);
  Eigen::Matrix<ADScalar, Eigen::Dynamic, 1> qv(model.nq());
  for (int i = 0; i < model.nq(); ++i) qv[i] = q[i];
  multibody::forwardKinematics<ADScalar>(model, data, qv);
  std::vector<ADScalar> out(3 * np);
  for (int p = 0; p < np; ++p) {
    const auto x = multibody::pointPosition<ADScalar>(model, data, p);
    for (int k = 0; k < 3; ++k) out[3 * p + k] = x[k];
  }
  tape_->positions.Dependent(q, out);
  tape_->positions.optimize();
}

PointInverseKinematics::~PointInverseKinematics() = default;

Eigen::Vector3d PointInverseKinematics::position(const Eigen::VectorXd& q, int point) const {
  const std::vector<double> x(q.data(), q.data() + q.size());
  const std::vector<double> y = tape_->positions.Forward(0, x);
  return Eigen::Vector3d(y[3 * point], y[3 * point + 1], y[3 * point + 2]);
}

double PointInverseKinematics::solve(Eigen::VectorXd& q, const std::vector<int>& free,
                                     const std::vector<PointTarget>& targets,
                                     const Eigen::VectorXd& reference, double regularization,
                                     int iterations) const {
  const int nf = static_cast<int>(free.size());
  const int nt = static_cast<int>(targets.size());
  const int np = static_cast<int>(model_.points().size());
  const Eigen::VectorXd lower = model_.lowerBounds(), upper = model_.upperBounds();
  auto residual = [&](const std::vector<double>& y, Eigen::VectorXd& r) {
    r.resize(3 * nt);
    for (int t = 0; t < nt; ++t)
      for (int k = 0; k < 3; ++k)
        r[3 * t + k] = targets[t].weight[k] * (y[3 * targets[t].point + k] - targets[t].target[k]);
  };
  Eigen::VectorXd r;
  double lambda = 1e-3;
  for (int it = 0; it < iterations; ++it) {
    const std::vector<double> x(q.data(), q.data() + q.size());
    const std::vector<double> y = tape_->positions.Forward(0, x);
    residual(y, r);
    const std::vector<double> jac = tape_->positions.Jacobian(x);  // (3 np) x nq, row major
    Eigen::MatrixXd j(3 * nt, nf);
    for (int t = 0; t < nt; ++t)
      for (int k = 0; k < 3; ++k)
        for (int f = 0; f < nf; ++f)
          j(3 * t + k, f) = targets[t].weight[k] * jac[(3 * targets[t].point + k) * model_.nq() + free[f]];
    Eigen::VectorXd reg(nf);
    for (int f = 0; f < nf; ++f) reg[f] = q[free[f]] - reference[free[f]];
    const double cost = r.squaredNorm() + regularization * reg.squaredNorm();
    Eigen::MatrixXd h = j.transpose() * j;
    h.diagonal().array() += regularization + lambda;
    const Eigen::VectorXd step = -h.ldlt().solve(j.transpose() * r + regularization * reg);
    Eigen::VectorXd trial = q;
    for (int f = 0; f < nf; ++f)
      trial[free[f]] = std::clamp(q[free[f]] + step[f], lower[free[f]], upper[free[f]]);
    const std::vector<double> xt(trial.data(), trial.data() + trial.size());
    Eigen::VectorXd rt;
    residual(tape_->positions.Forward(0, xt), rt);
    Eigen::VectorXd regt(nf);
    for (int f = 0; f < nf; ++f) regt[f] = trial[free[f]] - reference[free[f]];
    if (rt.squaredNorm() + regularization * regt.squaredNorm() < cost) {
      q = trial;
      lambda = std::max(lambda * 0.3, 1e-9);
      if (step.norm() < 1e-10) break;
    } else {
      lambda *= 10.0;
      if (lambda > 1e6) break;
    }
  }
  (void)np;
  const std::vector<double> x(q.data(), q.data() + q.size());
  residual(tape_->positions.Forward(0, x), r);
  return r.norm();
}

}  // namespace crutchgait::gait
