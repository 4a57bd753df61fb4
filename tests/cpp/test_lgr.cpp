// LGR points, weights, differentiation and integration matrices against independently known values.
#include <doctest/doctest.h>

#include <cmath>

#include "crutchgait/transcription/lgr.hpp"

using crutchgait::transcription::lagrangeInterpolate;
using crutchgait::transcription::lgrPoints;

namespace {

/// Gauss–Legendre rule on [a, b] with 20 points (exact for degree 39), by Newton on P_20: an independent
/// route to the integrals of Lagrange polynomials.
double gaussLegendre(const std::function<double(double)>& f, double a, double b) {
  const int n = 20;
  double sum = 0.0;
  for (int i = 1; i <= n; ++i) {
    double x = std::cos(M_PI * (i - 0.25) / (n + 0.5));
    double dp = 0.0;
    for (int it = 0; it < 50; ++it) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::fabs(dx) < 1e-16) break;
    }
    const double w = 2.0 / ((1.0 - x * x) * dp * dp);
    sum += w * f(0.5 * (b - a) * x + 0.5 * (a + b));
  }
  return 0.5 * (b - a) * sum;
}

}  // namespace

TEST_CASE("LGR points and weights match published values for N = 1, 2, 3") {
  const auto l1 = lgrPoints(1);
  CHECK(l1.points[0] == -1.0);
  CHECK(l1.weights[0] == doctest::Approx(2.0));
  CHECK(l1.differentiation(0, 0) == doctest::Approx(-0.5));
  CHECK(l1.differentiation(0, 1) == doctest::Approx(0.5));

  const auto l2 = lgrPoints(2);
  CHECK(l2.points[1] == doctest::Approx(1.0 / 3.0).epsilon(1e-15));
  CHECK(l2.weights[0] == doctest::Approx(0.5).epsilon(1e-15));
  CHECK(l2.weights[1] == doctest::Approx(1.5).epsilon(1e-15));

  const auto l3 = lgrPoints(3);
  const double s6 = std::sqrt(6.0);
  CHECK(l3.points[1] == doctest::Approx((1.0 - s6) / 5.0).epsilon(1e-15));
  CHECK(l3.points[2] == doctest::Approx((1.0 + s6) / 5.0).epsilon(1e-15));
  CHECK(l3.weights[0] == doctest::Approx(2.0 / 9.0).epsilon(1e-15));
  CHECK(l3.weights[1] == doctest::Approx((16.0 + s6) / 18.0).epsilon(1e-15));
  CHECK(l3.weights[2] == doctest::Approx((16.0 - s6) / 18.0).epsilon(1e-15));
}

TEST_CASE("LGR quadrature is exact to degree 2N-2 and the points are roots of P_{N-1} + P_N") {
  for (int n = 1; n <= 40; ++n) {
    const auto lgr = lgrPoints(n);
    CHECK(lgr.weights.sum() == doctest::Approx(2.0).epsilon(1e-13));
    for (int k = 1; k < n; ++k) CHECK(lgr.points[k] > lgr.points[k - 1]);
    CHECK(lgr.points[n - 1] < 1.0);
    for (int d = 0; d <= 2 * n - 2; ++d) {
      const double exact = (d % 2 == 0) ? 2.0 / (d + 1) : 0.0;
      double q = 0.0;
      for (int k = 0; k < n; ++k) q += lgr.weights[k] * std::pow(lgr.points[k], d);
      CHECK(q == doctest::Approx(exact).epsilon(1e-12).scale(1.0));
    }
  }
}

TEST_CASE("LGR differentiation matrix is exact for polynomials of degree <= N") {
  for (int n : {1, 2, 3, 5, 8, 13, 20}) {
    const auto lgr = lgrPoints(n);
    for (int d = 0; d <= n; ++d) {
      Eigen::VectorXd values(n + 1);
      for (int j = 0; j <= n; ++j) values[j] = std::pow(lgr.support[j], d);
      const Eigen::VectorXd derivative = lgr.differentiation * values;
      for (int i = 0; i < n; ++i) {
        const double exact = d == 0 ? 0.0 : d * std::pow(lgr.points[i], d - 1);
        CHECK(derivative[i] == doctest::Approx(exact).epsilon(1e-10).scale(1.0));
      }
    }
  }
}

TEST_CASE("LGR integration matrix integrates the Lagrange basis; its last row is the weights") {
  for (int n : {1, 2, 3, 4, 7, 12}) {
    const auto lgr = lgrPoints(n);
    for (int k = 0; k < n; ++k) {
      Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(n, 1);
      unit(k, 0) = 1.0;
      const auto basis = [&](double t) { return lagrangeInterpolate(lgr.points, unit, t)[0]; };
      for (int i = 0; i < n; ++i) {
        const double exact = gaussLegendre(basis, -1.0, lgr.support[i + 1]);
        CHECK(lgr.integration(i, k) == doctest::Approx(exact).epsilon(1e-11).scale(1.0));
      }
      CHECK(lgr.integration(n - 1, k) == doctest::Approx(lgr.weights[k]).epsilon(1e-12));
    }
  }
}

TEST_CASE("bad LGR degree names the value") {
  CHECK_THROWS_WITH(lgrPoints(0), doctest::Contains("degree 0"));
  CHECK_THROWS_WITH(lgrPoints(61), doctest::Contains("1..60"));
}
