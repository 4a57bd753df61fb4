// Checks a templated vector function's CppAD derivatives (first and second order) against central finite
// differences of the double evaluation (first order) and of the taped Jacobian (second order).
#pragma once

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "crutchgait/ad/cppad.hpp"

namespace crutchgait::testing {

struct DerivativeTolerance {
  double step = 1e-6;      ///< relative FD step: h_j = step·max(1, |x_j|)
  double relative = 1e-6;  ///< allowed |AD − FD| / max(1·floor, |AD|, |FD|) per entry
  double floor = 1.0;      ///< absolute scale below which errors are compared absolutely
  bool second_order = true;
};

/// f is a generic callable: std::vector<S> f(const std::vector<S>& x) for S = double and ADScalar.
/// CHECKs the largest normalised first- and second-order mismatch against tol.relative.
template <class F>
void checkDerivatives(F f, const std::vector<double>& x,
                      const DerivativeTolerance& tol = DerivativeTolerance()) {
  const std::size_t n = x.size();
  std::vector<ADScalar> ax(x.begin(), x.end());
  CppAD::Independent(ax);
  std::vector<ADScalar> ay = f(ax);
  CppAD::ADFun<double> tape(ax, ay);
  const std::size_t m = ay.size();

  // The tape reproduces the plain evaluation.
  const std::vector<double> y = f(x);
  const std::vector<double> y_tape = tape.Forward(0, x);
  for (std::size_t i = 0; i < m; ++i) {
    CHECK(std::abs(y_tape[i] - y[i]) <= 1e-12 * std::max(1.0, std::abs(y[i])));
  }

  auto mismatch = [&](double a, double b) {
    return std::abs(a - b) / std::max({tol.floor, std::abs(a), std::abs(b)});
  };
  auto step = [&](std::size_t j) { return tol.step * std::max(1.0, std::abs(x[j])); };

  const std::vector<double> jac = tape.Jacobian(x);  // row-major m × n
  double worst_first = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<double> xp = x, xm = x;
    const double h = step(j);
    xp[j] += h;
    xm[j] -= h;
    const std::vector<double> yp = f(xp), ym = f(xm);
    for (std::size_t i = 0; i < m; ++i) {
      const double fd = (yp[i] - ym[i]) / (2 * h);
      worst_first = std::max(worst_first, mismatch(jac[i * n + j], fd));
    }
  }
  CHECK(worst_first <= tol.relative);

  if (!tol.second_order) return;
  double worst_second = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    const std::vector<double> hess = tape.Hessian(x, i);  // n × n
    for (std::size_t j = 0; j < n; ++j) {
      std::vector<double> xp = x, xm = x;
      const double h = step(j);
      xp[j] += h;
      xm[j] -= h;
      const std::vector<double> jp = tape.Jacobian(xp), jm = tape.Jacobian(xm);
      for (std::size_t k = 0; k < n; ++k) {
        const double fd = (jp[i * n + k] - jm[i * n + k]) / (2 * h);
        worst_second = std::max(worst_second, mismatch(hess[j * n + k], fd));
      }
    }
  }
  CHECK(worst_second <= tol.relative);
}

}  // namespace crutchgait::testing
