// The compiled evaluation of a CppAD tape against CppAD's own zero-order sweep, for every operator the
// interpreter runs, with dynamic parameters, conditional expressions and outputs that are inputs or
// constants; and the error for an operator it does not run.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "crutchgait/transcription/compiled_tape.hpp"

using crutchgait::ADScalar;
using crutchgait::transcription::CompiledTape;

namespace {

double roundDown(const double& x) {
  return std::floor(x);
}
CPPAD_DISCRETE_FUNCTION(double, roundDown)

/// Every operator, on arguments inside their domains for x in [0.1, 0.9] and p in [0.5, 1.5].
std::vector<ADScalar> everyOperator(const std::vector<ADScalar>& x, const std::vector<ADScalar>& p) {
  const ADScalar &u = x[0], &v = x[1], &w = x[2];
  std::vector<ADScalar> y;
  y.push_back(u + v - w * p[0] / (v + 1.0));
  y.push_back(-u + abs(v - 0.5) + sign(w - 0.5));
  y.push_back(sqrt(u) + exp(v) + expm1(w) + log(u + p[1]) + log1p(v));
  y.push_back(sin(u) + cos(v) + tan(w) + sinh(u) + cosh(v) + tanh(w));
  y.push_back(asin(u) + acos(v) + atan(w) + asinh(u) + acosh(v + 1.0) + atanh(w));
  y.push_back(erf(u) + erfc(v) + pow(u, v) + pow(p[0], w) + CppAD::azmul(u - 0.5, v));
  y.push_back(CppAD::CondExpLt(u, v, sin(w), cos(w)) + CppAD::CondExpLe(v, w, u, v) +
              CppAD::CondExpEq(u, p[0], w, 2.0 * w) + CppAD::CondExpLt(v, w, p[1], u));
  // Ge and Gt become Lt and Le with the branches swapped in the graph form.
  y.push_back(CppAD::CondExpGe(u, v, u, w) + CppAD::CondExpGt(v, w, v, 3.0 * u));
  // Operations on dynamic parameters alone (recomputed when they change), and a sum mixing them in.
  y.push_back(sin(p[0]) * u + CppAD::CondExpLt(p[0], p[1], p[0], p[1]) * v + exp(p[1] - p[0]));
  y.push_back(u + p[0] - p[1] - v + w + 2.0);
  y.push_back(u + v + w + p[0] * u + p[1] * v + 3.0 * w);  // a cumulative sum after optimize()
  y.push_back(u);                                          // an output that is an input
  y.push_back(ADScalar(2.5));                              // an output that is a constant
  y.push_back(p[0] * p[1] + u);                            // arithmetic on dynamic parameters
  if (u < v) y.back() += 1.0;                              // a comparison recorded on the tape
  return y;
}

}  // namespace

TEST_CASE("the compiled tape agrees with CppAD's zero-order sweep on every operator") {
  std::vector<ADScalar> ax = {0.3, 0.6, 0.4}, ap = {1.0, 1.2};
  CppAD::Independent(ax, ap);
  CppAD::ADFun<double> f(ax, everyOperator(ax, ap));
  f.optimize("no_conditional_skip");  // as TapedFunction does
  CompiledTape compiled(f);
  CHECK(compiled.inputs() == 3);
  CHECK(compiled.dynamics() == 2);
  CHECK(compiled.outputs() == f.Range());

  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(0.1, 0.9), up(0.5, 1.5);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> x = {ux(rng), ux(rng), ux(rng)}, p = {up(rng), up(rng)};
    if (trial == 1) x[0] = p[0];  // the equal branch of CondExpEq
    f.new_dynamic(p);
    const std::vector<double> expected = f.Forward(0, x);
    std::vector<double> y(compiled.outputs());
    compiled.evaluate(p.data(), x.data(), y.data());
    for (std::size_t k = 0; k < y.size(); ++k) CHECK(y[k] == doctest::Approx(expected[k]).epsilon(1e-14));
  }
}

TEST_CASE("the compiled tape names an operator it does not run") {
  std::vector<ADScalar> ax = {0.3};
  CppAD::Independent(ax);
  std::vector<ADScalar> ay = {roundDown(ax[0] * 3.0)};
  CppAD::ADFun<double> f(ax, ay);
  CHECK_THROWS_WITH_AS(CompiledTape{f}, doctest::Contains("'discrete' is not supported"),
                       std::invalid_argument);
}
