#include "crutchgait/transcription/lgr.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>

namespace crutchgait::transcription {
namespace {

/// Legendre polynomials P_{n-1}(x), P_n(x) and the derivative of P_{n-1} + P_n, by the three-term recursion.
struct LegendrePair {
  long double previous, current, derivative_sum;
};

LegendrePair legendre(int n, long double x) {
  long double p_prev = 1.0L, p = x, dp_prev = 0.0L, dp = 1.0L;
  if (n == 0) return {0.0L, 1.0L, 0.0L};
  for (int k = 2; k <= n; ++k) {
    const long double p_next = ((2 * k - 1) * x * p - (k - 1) * p_prev) / k;
    const long double dp_next = dp_prev + (2 * k - 1) * p;
    p_prev = p;
    p = p_next;
    dp_prev = dp;
    dp = dp_next;
  }
  return {p_prev, p, dp_prev + dp};
}

/// Barycentric weights 1 / prod_{m != j} (x_j - x_m).
Eigen::VectorXd barycentricWeights(const Eigen::VectorXd& x) {
  const int n = static_cast<int>(x.size());
  Eigen::VectorXd w = Eigen::VectorXd::Ones(n);
  for (int j = 0; j < n; ++j)
    for (int m = 0; m < n; ++m)
      if (m != j) w[j] /= (x[j] - x[m]);
  return w;
}

}  // namespace

LgrPoints lgrPoints(int degree) {
  if (degree < 1 || degree > 60)
    throw std::invalid_argument("LGR degree " + std::to_string(degree) + " out of range: expected 1..60");
  const int n = degree;
  LgrPoints lgr;
  lgr.degree = n;
  lgr.points.resize(n);
  lgr.points[0] = -1.0;
  if (n > 1) {
    // The interior points are the zeros of the Jacobi polynomial P^(0,1)_{N-1} (Golub–Welsch), polished by
    // Newton on P_{N-1} + P_N in extended precision.
    const int m = n - 1;
    Eigen::MatrixXd jacobi = Eigen::MatrixXd::Zero(m, m);
    for (int k = 0; k < m; ++k) {
      jacobi(k, k) = 1.0 / ((2.0 * k + 1.0) * (2.0 * k + 3.0));
      if (k + 1 < m) {
        const double kk = k + 1;
        jacobi(k, k + 1) = jacobi(k + 1, k) = std::sqrt(kk * (kk + 1.0)) / (2.0 * kk + 1.0);
      }
    }
    const Eigen::VectorXd roots = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(jacobi).eigenvalues();
    for (int k = 0; k < m; ++k) {
      long double x = roots[k];
      for (int it = 0; it < 10; ++it) {
        const LegendrePair p = legendre(n, x);
        const long double step = (p.previous + p.current) / p.derivative_sum;
        x -= step;
        if (std::fabs(static_cast<double>(step)) < 1e-19) break;
      }
      lgr.points[k + 1] = static_cast<double>(x);
    }
  }
  lgr.weights.resize(n);
  lgr.weights[0] = 2.0 / (static_cast<double>(n) * n);
  for (int k = 1; k < n; ++k) {
    const long double x = lgr.points[k];
    const long double p = legendre(n - 1, x).current;
    lgr.weights[k] = static_cast<double>((1.0L - x) / (static_cast<long double>(n) * n * p * p));
  }
  lgr.support.resize(n + 1);
  lgr.support << lgr.points, 1.0;
  const Eigen::VectorXd bary = barycentricWeights(lgr.support);
  lgr.differentiation = Eigen::MatrixXd::Zero(n, n + 1);
  for (int i = 0; i < n; ++i) {
    double diagonal = 0.0;
    for (int j = 0; j <= n; ++j) {
      if (j == i) continue;
      const double d = (bary[j] / bary[i]) / (lgr.support[i] - lgr.support[j]);
      lgr.differentiation(i, j) = d;
      diagonal -= d;
    }
    lgr.differentiation(i, i) = diagonal;
  }
  lgr.integration = lgr.differentiation.rightCols(n).inverse();
  return lgr;
}

Eigen::RowVectorXd lagrangeInterpolate(const Eigen::VectorXd& nodes, const Eigen::MatrixXd& values,
                                       double t) {
  const Eigen::VectorXd bary = barycentricWeights(nodes);
  Eigen::RowVectorXd numerator = Eigen::RowVectorXd::Zero(values.cols());
  double denominator = 0.0;
  for (int j = 0; j < nodes.size(); ++j) {
    const double dt = t - nodes[j];
    if (dt == 0.0) return values.row(j);
    const double c = bary[j] / dt;
    numerator += c * values.row(j);
    denominator += c;
  }
  return numerator / denominator;
}

}  // namespace crutchgait::transcription
