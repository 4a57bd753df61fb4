#include "crutchgait/nlp/derivative_check.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

namespace crutchgait::nlp {
namespace {

Eigen::MatrixXd denseJacobian(transcription::SparseNlp& nlp, const Eigen::VectorXd& x) {
  std::vector<double> values(nlp.jacobianRows().size());
  nlp.jacobianValues(x.data(), values.data());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(nlp.constraintCount(), nlp.variableCount());
  for (std::size_t k = 0; k < values.size(); ++k)
    J(nlp.jacobianRows()[k], nlp.jacobianCols()[k]) += values[k];
  return J;
}

Eigen::VectorXd lagrangianGradient(transcription::SparseNlp& nlp, const Eigen::VectorXd& x, double sigma,
                                   const Eigen::VectorXd& lambda) {
  Eigen::VectorXd grad(nlp.variableCount());
  nlp.objectiveGradient(x.data(), grad.data());
  return sigma * grad + denseJacobian(nlp, x).transpose() * lambda;
}

}  // namespace

DerivativeCheckReport checkDerivatives(transcription::SparseNlp& nlp, Eigen::VectorXd x,
                                       const DerivativeCheckOptions& options) {
  const int n = nlp.variableCount(), m = nlp.constraintCount();
  if (x.size() == 0) x = nlp.initialPoint();
  if (x.size() != n)
    throw std::invalid_argument("derivative check: point has " + std::to_string(x.size()) +
                                " entries, expected " + std::to_string(n));
  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd lambda(m);
  for (int i = 0; i < m; ++i) lambda[i] = uniform(rng);
  const double sigma = 0.5 + 0.5 * std::fabs(uniform(rng));

  DerivativeCheckReport report;
  std::vector<DerivativeMismatch> all;
  const auto compare = [&](const std::string& what, const std::string& row, const std::string& col,
                           double exact, double fd, double& worst) {
    const double error = std::fabs(exact - fd) / std::max({1.0, std::fabs(exact), std::fabs(fd)});
    worst = std::max(worst, error);
    ++report.checked_entries;
    if (error > options.tolerance) all.push_back({what, row, col, exact, fd, error});
  };

  Eigen::VectorXd gradient(n);
  nlp.objectiveGradient(x.data(), gradient.data());
  const Eigen::MatrixXd J = denseJacobian(nlp, x);
  // Exact Hessian (lower triangle) made symmetric.
  std::vector<double> hv(nlp.hessianRows().size());
  nlp.hessianValues(x.data(), sigma, lambda.data(), hv.data());
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t k = 0; k < hv.size(); ++k) {
    const int r = nlp.hessianRows()[k], c = nlp.hessianCols()[k];
    H(r, c) += hv[k];
    if (r != c) H(c, r) += hv[k];
  }
  Eigen::VectorXd gp(m), gm(m);
  for (int i = 0; i < n; ++i) {
    const double h = options.relative_step * std::max(1.0, std::fabs(x[i]));
    Eigen::VectorXd xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    const std::string col = nlp.variableName(i);
    compare("gradient", "objective", col, gradient[i],
            (nlp.objective(xp.data()) - nlp.objective(xm.data())) / (2 * h), report.gradient_error);
    nlp.constraints(xp.data(), gp.data());
    nlp.constraints(xm.data(), gm.data());
    const Eigen::VectorXd dg = (gp - gm) / (2 * h);
    for (int r = 0; r < m; ++r)
      if (J(r, i) != 0.0 || dg[r] != 0.0)
        compare("jacobian", nlp.constraintName(r), col, J(r, i), dg[r], report.jacobian_error);
    const Eigen::VectorXd dl =
        (lagrangianGradient(nlp, xp, sigma, lambda) - lagrangianGradient(nlp, xm, sigma, lambda)) / (2 * h);
    for (int r = 0; r < n; ++r)
      if (H(r, i) != 0.0 || dl[r] != 0.0)
        compare("hessian", nlp.variableName(r), col, H(r, i), dl[r], report.hessian_error);
  }
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.error > b.error; });
  if (static_cast<int>(all.size()) > options.max_reported) all.resize(options.max_reported);
  report.mismatches = std::move(all);
  return report;
}

std::string DerivativeCheckReport::format() const {
  std::ostringstream os;
  os << "derivative check: " << checked_entries << " entries, worst relative errors gradient "
     << gradient_error << ", jacobian " << jacobian_error << ", hessian " << hessian_error
     << (passed() ? " (passed)" : " (FAILED)") << "\n";
  for (const auto& e : mismatches)
    os << "  " << e.what << " d(" << e.row << ")/d(" << e.column << "): exact " << e.exact
       << ", finite difference " << e.finite_difference << "\n";
  return os.str();
}

}  // namespace crutchgait::nlp
