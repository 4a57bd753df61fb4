// The CppAD Jacobian of inverse dynamics against central finite differences of the double RNEA, and its
// qdd block against the mass matrix (exact).
//
// Tolerances: central differences with step h = 1e-6 (per unit of the input) have truncation error
// O(h^2 |tau'''|) ~ 1e-12 and rounding error O(eps |tau| / h) ~ 1e-10 |tau|; the check is
// |J_ad - J_fd| <= 1e-6 (1 + |J|_max) entrywise, well above both and far below any real derivative error.
// The qdd block equals M(q) to 1e-12 relative (two exact computations).
#include <doctest/doctest.h>

#include <random>

#include "crutchgait/biomech/human_model.hpp"
#include "crutchgait/multibody.hpp"
#include "crutchgait/multibody/inverse_dynamics_jacobian.hpp"
#include "crutchgait/testing/random_model.hpp"

using namespace crutchgait::multibody;
using crutchgait::testing::randomModelSpec;

using crutchgait::testing::randomVector;

namespace {

/// Central finite differences of tau over x = (q, qd, qdd).
Eigen::MatrixXd finiteDifferenceJacobian(const Model& model, const Eigen::VectorXd& x, double h) {
  const int n = model.nq();
  Data<double> data(model);
  auto tau = [&](const Eigen::VectorXd& xs) {
    return Eigen::VectorXd(inverseDynamics<double>(model, data, xs.head(n), xs.segment(n, n), xs.tail(n)));
  };
  Eigen::MatrixXd j(n, 3 * n);
  for (int k = 0; k < 3 * n; ++k) {
    Eigen::VectorXd xp = x, xm = x;
    xp[k] += h;
    xm[k] -= h;
    j.col(k) = (tau(xp) - tau(xm)) / (2 * h);
  }
  return j;
}

void checkAgainstFiniteDifferences(const Model& model, InverseDynamicsJacobian& jacobian, unsigned seed) {
  const int n = model.nq();
  std::mt19937 rng(seed);
  Data<double> data(model);
  for (int trial = 0; trial < 3; ++trial) {
    CAPTURE(trial);
    Eigen::VectorXd x(3 * n);
    x << model.defaultConfiguration() + 0.5 * randomVector(rng, n), 2.0 * randomVector(rng, n),
        5.0 * randomVector(rng, n);
    jacobian.evaluate(x.head(n), x.segment(n, n), x.tail(n));
    Eigen::MatrixXd ad;
    jacobian.toDense(ad);
    const Eigen::MatrixXd fd = finiteDifferenceJacobian(model, x, 1e-6);
    const double scale = 1.0 + ad.cwiseAbs().maxCoeff();
    CHECK((ad - fd).cwiseAbs().maxCoeff() <= 1e-6 * scale);
    // Entries outside the structural pattern are zero in the finite differences too.
    Eigen::MatrixXd outside = fd;
    for (int k = 0; k < jacobian.nonZeros(); ++k) outside(jacobian.rows()[k], jacobian.cols()[k]) = 0.0;
    CHECK(outside.cwiseAbs().maxCoeff() <= 1e-6 * scale);
    // d tau / d qdd = M(q), exactly.
    const Eigen::MatrixXd m = massMatrix<double>(model, data, x.head(n));
    CHECK((ad.rightCols(n) - m).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + m.cwiseAbs().maxCoeff()));
  }
}

}  // namespace

TEST_CASE("AD Jacobian of inverse dynamics matches finite differences on random trees") {
  for (unsigned seed : {1u, 4u, 9u, 16u}) {
    CAPTURE(seed);
    const Model model(randomModelSpec(seed, 10));
    InverseDynamicsJacobian jacobian(model);
    CHECK(jacobian.nq() == model.nq());
    CHECK(jacobian.mode() != JacobianMode::Automatic);
    CHECK(jacobian.colours() > 0);
    CHECK(jacobian.colours() <= 3 * model.nq());
    checkAgainstFiniteDifferences(model, jacobian, seed);
  }
}

TEST_CASE("AD Jacobian of inverse dynamics matches finite differences on the 2D, 2.5D and 3D human models") {
  using namespace crutchgait::biomech;
  for (const std::string& subject : referenceSubjectNames()) {
    for (const Dimension dimension : {Dimension::D2, Dimension::D2_5, Dimension::D3}) {
      CAPTURE(subject);
      CAPTURE(dimensionName(dimension));
      const Model model(buildHumanModelSpec(referenceSubject(subject), dimension));
      InverseDynamicsJacobian jacobian(model);
      checkAgainstFiniteDifferences(model, jacobian, 31);
    }
  }
}

TEST_CASE("forward and reverse sweeps give the same Jacobian") {
  const Model model(randomModelSpec(21, 12));
  InverseDynamicsJacobian forward(model, JacobianMode::Forward), reverse(model, JacobianMode::Reverse);
  CHECK(forward.mode() == JacobianMode::Forward);
  CHECK(reverse.mode() == JacobianMode::Reverse);
  REQUIRE(forward.rows() == reverse.rows());
  REQUIRE(forward.cols() == reverse.cols());
  std::mt19937 rng(2);
  const int n = model.nq();
  const Eigen::VectorXd q = randomVector(rng, n), qd = randomVector(rng, n), qdd = randomVector(rng, n);
  const Eigen::VectorXd a = forward.evaluate(q, qd, qdd);
  const Eigen::VectorXd b = reverse.evaluate(q, qd, qdd);
  CHECK((a - b).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + a.cwiseAbs().maxCoeff()));
}

TEST_CASE("the sparsity pattern is exploited: a branch does not depend on a sibling branch") {
  // Two 1-DOF pendulums hanging from the ground: tau of one does not depend on the other's state.
  ModelSpec spec;
  for (int b = 0; b < 2; ++b) {
    BodySpec body;
    body.name = "arm" + std::to_string(b);
    body.mass = 1.0;
    body.com = Vec3(0.0, -0.5, 0.0);
    body.inertia = Mat3::Identity() * 0.1;
    spec.bodies.push_back(body);
    JointSpec joint;
    joint.name = "pin" + std::to_string(b);
    joint.parent = "ground";
    joint.child = body.name;
    JointStepSpec step;
    step.coordinate = "angle" + std::to_string(b);
    joint.steps.push_back(step);
    spec.joints.push_back(joint);
  }
  const Model model(spec);
  InverseDynamicsJacobian jacobian(model);
  // Row i depends on q_i and qdd_i only (no velocity terms for a single pin about a fixed axis).
  CHECK(jacobian.nonZeros() == 4);
  for (int k = 0; k < jacobian.nonZeros(); ++k) CHECK(jacobian.cols()[k] % 2 == jacobian.rows()[k]);
  // Columns of different rows share a colour: 2 forward directions; the rows share no column: 1 reverse
  // sweep.
  CHECK(jacobian.mode() == JacobianMode::Forward);
  CHECK(jacobian.colours() == 2);
  CHECK(InverseDynamicsJacobian(model, JacobianMode::Reverse).colours() == 1);
}

TEST_CASE("evaluate names a wrongly sized argument") {
  const Model model(randomModelSpec(3, 4));
  InverseDynamicsJacobian jacobian(model);
  const Eigen::VectorXd ok = Eigen::VectorXd::Zero(model.nq()), bad = Eigen::VectorXd::Zero(model.nq() + 1);
  CHECK_THROWS_WITH_AS(jacobian.evaluate(ok, bad, ok), doctest::Contains("qd has"), std::invalid_argument);
}
