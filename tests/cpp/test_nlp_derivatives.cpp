// Exact derivatives (tape-assembled gradient, Jacobian and Hessian of the Lagrangian) against finite
// differences, for every test problem and for a random dense nonlinear multi-phase problem.
#include <doctest/doctest.h>

#include <random>

#include "crutchgait/nlp/derivative_check.hpp"
#include "crutchgait/testing/test_problems.hpp"
#include "crutchgait/transcription/transcription.hpp"

using namespace crutchgait;
using transcription::CollocationForm;
using transcription::Mesh;
using transcription::Transcription;

namespace {

Eigen::VectorXd perturbed(const Transcription& tr, unsigned seed, double amount = 0.2) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amount, amount);
  Eigen::VectorXd x = tr.initialPoint();
  for (int i = 0; i < x.size(); ++i) x[i] += u(rng) * std::max(1.0, std::fabs(x[i]));
  return x;
}

/// Random dense smooth map w -> y: y_i = sin(a_i.w) + 0.3 (b_i.w)^2 + 0.2 exp(0.3 c_i.w) (c_i.w).
struct RandomDenseFunction {
  Eigen::MatrixXd a, b, c;
  RandomDenseFunction(int outputs, int inputs, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.6, 0.6);
    a = b = c = Eigen::MatrixXd(outputs, inputs);
    for (auto* m : {&a, &b, &c})
      for (int i = 0; i < outputs; ++i)
        for (int j = 0; j < inputs; ++j) (*m)(i, j) = u(rng);
  }
  template <class S>
  ocp::Vector<S> operator()(const ocp::Vector<S>& w) const {
    using std::exp;
    using std::sin;
    ocp::Vector<S> y(a.rows());
    for (int i = 0; i < a.rows(); ++i) {
      S sa = 0, sb = 0, sc = 0;
      for (int j = 0; j < a.cols(); ++j) {
        sa += a(i, j) * w[j];
        sb += b(i, j) * w[j];
        sc += c(i, j) * w[j];
      }
      y[i] = sin(sa) + 0.3 * sb * sb + 0.2 * exp(0.3 * sc) * sc;
    }
    return y;
  }
};

/// Two phases, every function a random dense function of everything it sees (x, u, p, t, t0, tf, data).
ocp::Problem randomDenseProblem(unsigned seed) {
  ocp::Problem problem;
  problem.addParameter("p0", {-2, 2});
  problem.addParameter("p1", {-2, 2});
  const int nx = 3, nu = 2, nd = 2, nc = 2, nq = 2, np = 2;
  const int node_inputs = nx + nu + np + 3 + nd;
  for (int k = 0; k < 2; ++k) {
    ocp::Phase& ph = problem.addPhase("phase" + std::to_string(k));
    for (int i = 0; i < nx; ++i) ph.addState("x" + std::to_string(i), {-5, 5});
    for (int i = 0; i < nu; ++i) ph.addControl("u" + std::to_string(i), {-5, 5});
    ph.addData("d0");
    ph.addData("d1");
    ph.setNodeData([](const ocp::NodeInfo& n) {
      Eigen::VectorXd d(2);
      d << std::sin(3.0 * n.s + n.phase), n.node % 3 == 0 ? 1.0 : 0.5;
      return d;
    });
    ph.setInitialTime({k * 1.0, k * 1.0 + 0.5});
    ph.setFinalTime({k * 1.0 + 0.6, k * 1.0 + 1.0});
    const RandomDenseFunction f(nx + nc + nq, node_inputs, seed * 10 + k);
    const auto inputs = [](const auto& in) {
      using S = typename std::decay_t<decltype(in.x)>::Scalar;
      ocp::Vector<S> w(in.x.size() + in.u.size() + in.p.size() + 3 + in.data.size());
      w << in.x, in.u, in.p, in.t, in.t0, in.tf, in.data;
      return w;
    };
    ph.declarePathConstraint("c0", {-10, 10});
    ph.declarePathConstraint("c1", {-10, 10});
    ph.declareIntegral("L0", 0.7);
    ph.declareIntegral("L1", 1.3);
    ph.addNodeFunction(
        [f, inputs, nx, nc, nq](const auto& in, auto& out) {
          const auto y = f(inputs(in));
          out.dynamics = y.head(nx);
          out.path = y.segment(nx, nc);
          out.integrands = y.tail(nq);
        },
        true);
  }
  const int endpoint_inputs = 2 * (2 + 2 * nx) + np;
  const RandomDenseFunction e(3, endpoint_inputs, seed * 10 + 7);
  const auto endpoint_inputs_of = [endpoint_inputs](const auto& in) {
    using S = typename std::decay_t<decltype(in.p)>::Scalar;
    ocp::Vector<S> w(endpoint_inputs);
    int k = 0;
    for (const auto& ph : in.phases) {
      w[k++] = ph.t0;
      for (int i = 0; i < ph.x0.size(); ++i) w[k++] = ph.x0[i];
      w[k++] = ph.tf;
      for (int i = 0; i < ph.xf.size(); ++i) w[k++] = ph.xf[i];
    }
    for (int i = 0; i < in.p.size(); ++i) w[k++] = in.p[i];
    return w;
  };
  problem.addBoundaryConstraints({"b0", "b1"}, {{-1, 1}, {-1, 1}},
                                 [e, endpoint_inputs_of](const auto& in, auto& c) {
                                   const auto y = e(endpoint_inputs_of(in));
                                   c = y.head(2);
                                 });
  problem.addMayer(
      "phi", [e, endpoint_inputs_of](const auto& in) { return e(endpoint_inputs_of(in))[2]; }, 0.9);
  problem.addLinkage(0, 1, {"x0"});
  return problem;
}

}  // namespace

TEST_CASE("derivatives of every test problem match finite differences") {
  for (const auto& name : testing::testProblemNames()) {
    for (auto form : {CollocationForm::Differentiation, CollocationForm::Integration}) {
      CAPTURE(name);
      const auto t = testing::makeTestProblem(name);
      transcription::TranscriptionOptions options;
      options.form = form;
      Transcription tr(t.problem, {Mesh::fromBreaks({0.0, 0.3, 0.55, 1.0}, 3)}, t.guess, options);
      const auto report = nlp::checkDerivatives(tr, perturbed(tr, 3));
      INFO(report.format());
      CHECK(report.passed());
      CHECK(report.checked_entries > 0);
    }
  }
}

TEST_CASE("a random dense nonlinear two-phase problem has exact derivatives") {
  for (unsigned seed : {1u, 2u}) {
    for (auto form : {CollocationForm::Differentiation, CollocationForm::Integration}) {
      transcription::TranscriptionOptions options;
      options.form = form;
      Transcription tr(randomDenseProblem(seed), {Mesh{{0.0, 0.4, 1.0}, {2, 3}}, Mesh::uniform(2, 2)}, {},
                       options);
      const auto report = nlp::checkDerivatives(tr, perturbed(tr, seed, 0.5));
      INFO(report.format());
      CHECK(report.passed());
      CHECK(report.hessian_error < 1e-5);
      // Dense blocks: every node's Hessian block couples all of its inputs.
      CHECK(tr.hessianRows().size() > 300);
    }
  }
}

TEST_CASE("the derivative checker finds a wrong derivative") {
  // A SparseNlp whose Jacobian is deliberately wrong by 1 % in one entry.
  struct Wrong : transcription::SparseNlp {
    Eigen::VectorXd xl = Eigen::VectorXd::Constant(2, -10), xu = Eigen::VectorXd::Constant(2, 10),
                    gl = Eigen::VectorXd::Zero(1), gu = Eigen::VectorXd::Zero(1),
                    x0 = Eigen::VectorXd::Ones(2);
    std::vector<int> jr{0, 0}, jc{0, 1}, hr{0, 1, 1}, hc{0, 0, 1};
    int variableCount() const override { return 2; }
    int constraintCount() const override { return 1; }
    const Eigen::VectorXd& variableLower() const override { return xl; }
    const Eigen::VectorXd& variableUpper() const override { return xu; }
    const Eigen::VectorXd& constraintLower() const override { return gl; }
    const Eigen::VectorXd& constraintUpper() const override { return gu; }
    const Eigen::VectorXd& initialPoint() const override { return x0; }
    double objective(const double* x) override { return x[0] * x[1]; }
    void objectiveGradient(const double* x, double* g) override { g[0] = x[1], g[1] = x[0]; }
    void constraints(const double* x, double* g) override { g[0] = x[0] * x[0] + x[1]; }
    const std::vector<int>& jacobianRows() const override { return jr; }
    const std::vector<int>& jacobianCols() const override { return jc; }
    void jacobianValues(const double* x, double* v) override { v[0] = 2.02 * x[0], v[1] = 1.0; }
    const std::vector<int>& hessianRows() const override { return hr; }
    const std::vector<int>& hessianCols() const override { return hc; }
    void hessianValues(const double*, double s, const double* l, double* v) override {
      v[0] = 2 * l[0], v[1] = s, v[2] = 0;
    }
  } wrong;
  const auto report = nlp::checkDerivatives(wrong);
  CHECK_FALSE(report.passed());
  REQUIRE(!report.mismatches.empty());
  CHECK(report.mismatches[0].what == "jacobian");
  CHECK(report.mismatches[0].column == "x[0]");
}
