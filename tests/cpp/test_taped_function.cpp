// TapedFunction's values, gradient, sparse Jacobian and sparse Hessian (recorded compressed sweeps,
// evaluated by CompiledTape) against CppAD's own dense derivatives of the same function, with dynamic
// parameters changed between evaluations; and a linear function, whose Hessian pattern is empty.
#include <doctest/doctest.h>

#include <random>

#include "crutchgait/transcription/taped_function.hpp"

using crutchgait::ADScalar;
using crutchgait::transcription::TapedFunction;

namespace {

template <class V>
void sparseNonlinear(const V& z, const V& p, V& y) {
  using std::exp;
  using std::sin;
  using std::tanh;
  y.resize(5);
  y[0] = sin(z[0] * z[1]) + p[0] * z[2];
  y[1] = exp(0.3 * z[3]) * z[4] - z[5] * z[5] * p[1];
  y[2] = z[0] + 2.0 * z[5];
  y[3] = tanh(z[1] + p[0] * z[3]) * z[2];
  y[4] = z[4] * z[4] * z[4] + sin(p[1]) * z[0] * z[5];
}

/// Dense value at (row, col) of a row-major matrix with `cols` columns.
double at(const std::vector<double>& dense, std::size_t cols, std::size_t row, std::size_t col) {
  return dense[row * cols + col];
}

}  // namespace

TEST_CASE("taped derivatives equal CppAD's dense Jacobian and Hessian, and their patterns are complete") {
  const int n = 6, m = 5;
  const TapedFunction::Recorder record = [](const TapedFunction::ADVector& z,
                                            const TapedFunction::ADVector& p,
                                            TapedFunction::ADVector& y) { sparseNonlinear(z, p, y); };
  TapedFunction taped(record, Eigen::VectorXd::Constant(n, 0.5), Eigen::Vector2d(1.0, 2.0), m);

  std::vector<ADScalar> az(n, 0.5), ap = {1.0, 2.0};
  CppAD::Independent(az, ap);
  TapedFunction::ADVector zv = Eigen::Map<TapedFunction::ADVector>(az.data(), n), pv(2), yv;
  pv << ap[0], ap[1];
  sparseNonlinear(zv, pv, yv);
  CppAD::ADFun<double> reference(az, std::vector<ADScalar>(yv.data(), yv.data() + m));

  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<double> z(n), w(m), p = {u(rng), u(rng)};
    for (double& v : z) v = u(rng);
    for (double& v : w) v = u(rng);
    taped.setDynamic(Eigen::Map<Eigen::VectorXd>(p.data(), 2));
    reference.new_dynamic(p);

    std::vector<double> y(m), grad(n), jac(taped.jacobianRows().size()), hes(taped.hessianRows().size());
    taped.values(z.data(), y.data());
    taped.gradient(z.data(), w.data(), grad.data());
    taped.jacobian(z.data(), jac.data());
    taped.hessian(z.data(), w.data(), hes.data());
    const std::vector<double> y_ref = reference.Forward(0, z);
    const std::vector<double> jac_ref = reference.Jacobian(z);    // m x n
    const std::vector<double> hes_ref = reference.Hessian(z, w);  // n x n
    for (int i = 0; i < m; ++i) CHECK(y[i] == doctest::Approx(y_ref[i]).epsilon(1e-14));
    for (int j = 0; j < n; ++j) {
      double expected = 0.0;
      for (int i = 0; i < m; ++i) expected += w[i] * at(jac_ref, n, i, j);
      CHECK(grad[j] == doctest::Approx(expected).epsilon(1e-13));
    }
    std::vector<double> jac_dense(m * n, 0.0), hes_dense(n * n, 0.0);
    for (std::size_t k = 0; k < jac.size(); ++k)
      jac_dense[taped.jacobianRows()[k] * n + taped.jacobianCols()[k]] = jac[k];
    for (std::size_t k = 0; k < hes.size(); ++k)
      hes_dense[taped.hessianRows()[k] * n + taped.hessianCols()[k]] = hes[k];
    for (std::size_t k = 0; k < jac_dense.size(); ++k)
      CHECK(jac_dense[k] == doctest::Approx(jac_ref[k]).epsilon(1e-13));
    for (std::size_t k = 0; k < hes_dense.size(); ++k)
      CHECK(hes_dense[k] == doctest::Approx(hes_ref[k]).epsilon(1e-13));
  }
}

TEST_CASE("a linear function has an empty Hessian pattern and a constant Jacobian") {
  const TapedFunction::Recorder record = [](const TapedFunction::ADVector& z,
                                            const TapedFunction::ADVector& p, TapedFunction::ADVector& y) {
    y.resize(2);
    y[0] = 2.0 * z[0] - z[2] + p[0];
    y[1] = 3.0 * z[1];
  };
  TapedFunction taped(record, Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::VectorXd::Constant(1, 4.0), 2);
  CHECK(taped.hessianRows().empty());
  REQUIRE(taped.jacobianRows().size() == 3);
  const std::vector<double> z = {1.0, -2.0, 0.5}, w = {1.0, 1.0};
  std::vector<double> jac(3), y(2);
  taped.jacobian(z.data(), jac.data());
  taped.hessian(z.data(), w.data(), nullptr);  // nothing to write
  taped.setDynamic(Eigen::VectorXd::Constant(1, -1.0));
  taped.values(z.data(), y.data());
  CHECK(y[0] == doctest::Approx(2.0 - 0.5 - 1.0));
  CHECK(y[1] == doctest::Approx(-6.0));
  for (std::size_t k = 0; k < 3; ++k) {
    const std::size_t r = taped.jacobianRows()[k], c = taped.jacobianCols()[k];
    const double expected = r == 0 ? (c == 0 ? 2.0 : -1.0) : 3.0;
    CHECK(jac[k] == expected);
  }
}
