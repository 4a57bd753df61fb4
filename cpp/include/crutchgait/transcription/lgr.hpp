// Legendre–Gauss–Radau (LGR) collocation on the reference interval [-1, 1]: points, quadrature weights,
// differentiation and integration matrices (the "Radau pseudospectral method" of GPOPS-II).
#pragma once

#include <Eigen/Core>

namespace crutchgait::transcription {

/// LGR data for `degree` = N collocation points. The collocation points tau_0 = -1 < ... < tau_{N-1} < 1
/// are the roots of P_{N-1} + P_N; the state support points are those plus the end point +1.
struct LgrPoints {
  int degree = 0;
  Eigen::VectorXd points;   ///< N collocation points, points[0] = -1
  Eigen::VectorXd support;  ///< N + 1 support points: the collocation points followed by +1
  Eigen::VectorXd weights;  ///< N quadrature weights, exact for polynomials of degree 2N - 2
  /// N x (N+1): derivative at collocation point i of the Lagrange basis polynomial of support point j.
  Eigen::MatrixXd differentiation;
  /// N x N: integral from -1 to support point i+1 of the Lagrange basis polynomial (on the collocation
  /// points) of collocation point k; equals the inverse of the last N columns of `differentiation`.
  Eigen::MatrixXd integration;
};

/// Computes the LGR points, weights and matrices for 1 <= degree <= 60 (throws std::invalid_argument).
LgrPoints lgrPoints(int degree);

/// Barycentric Lagrange interpolation: value at `t` of the polynomial through (nodes[i], values.row(i)).
Eigen::RowVectorXd lagrangeInterpolate(const Eigen::VectorXd& nodes, const Eigen::MatrixXd& values, double t);

}  // namespace crutchgait::transcription
