// Consistency of the multibody algorithms on random trees: RNEA vs CRBA, forward/inverse round trip,
// point kinematics vs finite differences, energy balance, external forces vs virtual work.
#include <doctest/doctest.h>

#include <random>

#include "crutchgait/multibody.hpp"
#include "crutchgait/testing/random_model.hpp"

using namespace crutchgait::multibody;
using crutchgait::testing::randomModelSpec;
using crutchgait::testing::randomVector;

TEST_CASE("inverse dynamics equals M qdd + h and forward dynamics inverts it") {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Model model(randomModelSpec(seed, 9));
    Data<double> data(model);
    std::mt19937 rng(seed);
    const int n = model.nq();
    const Eigen::VectorXd q = randomVector(rng, n), qd = randomVector(rng, n), qdd = randomVector(rng, n);
    const Eigen::VectorXd tau = inverseDynamics<double>(model, data, q, qd, qdd);
    const Eigen::VectorXd h = inverseDynamics<double>(model, data, q, qd, Eigen::VectorXd::Zero(n));
    const Eigen::MatrixXd m = massMatrix<double>(model, data, q);
    CHECK((m - m.transpose()).norm() < 1e-12);
    CHECK((m * qdd + h - tau).norm() < 1e-10 * (1.0 + tau.norm()));
    // Mass matrix column j is the inverse dynamics of a unit acceleration without gravity or velocity.
    const Eigen::VectorXd qdd_back = forwardDynamics<double>(model, data, q, qd, tau);
    CHECK((qdd_back - qdd).norm() < 1e-9 * (1.0 + qdd.norm()));
  }
}

TEST_CASE("point velocity and acceleration agree with finite differences of position") {
  const Model model(randomModelSpec(7, 8));
  Data<double> data(model);
  std::mt19937 rng(3);
  const int n = model.nq();
  const Eigen::VectorXd q = randomVector(rng, n), qd = randomVector(rng, n), qdd = randomVector(rng, n);
  const Vec3 point(0.1, -0.2, 0.3);
  const int body = model.numBodies() - 1;
  auto position = [&](double t) {
    const Eigen::VectorXd qt = q + t * qd + 0.5 * t * t * qdd;
    forwardKinematics<double>(model, data, qt);
    return Vec3(bodyPointPosition<double>(model, data, body, point));
  };
  const double h = 1e-4;
  const Vec3 v_fd = (position(h) - position(-h)) / (2 * h);
  const Vec3 a_fd = (position(h) - 2 * position(0) + position(-h)) / (h * h);
  forwardKinematics<double>(model, data, q, qd, qdd);
  CHECK((bodyPointVelocity<double>(model, data, body, point) - v_fd).norm() < 1e-6);
  CHECK((bodyPointAcceleration<double>(model, data, body, point) - a_fd).norm() < 1e-4);
}

TEST_CASE("an external force enters inverse dynamics as J^T f") {
  const Model model(randomModelSpec(11, 7));
  Data<double> data(model);
  std::mt19937 rng(5);
  const int n = model.nq();
  const Eigen::VectorXd q = randomVector(rng, n), qd = randomVector(rng, n), qdd = randomVector(rng, n);
  ExternalForce<double> f;
  f.body = model.numBodies() - 1;
  f.point = Vec3(0.2, 0.1, -0.1);
  f.force = Vec3(3.0, -20.0, 7.0);
  f.moment = Vec3(0.5, 0.0, -1.0);
  const Eigen::VectorXd tau0 = inverseDynamics<double>(model, data, q, qd, qdd);
  const Eigen::VectorXd tau1 = inverseDynamics<double>(model, data, q, qd, qdd, {f});
  // Virtual work: dtau_k = -(f . dp/dq_k + m . dtheta/dq_k), from finite differences of the kinematics.
  const double h = 1e-6;
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd qp = q, qm = q;
    qp[k] += h;
    qm[k] -= h;
    forwardKinematics<double>(model, data, qp);
    const Vec3 pp = bodyPointPosition<double>(model, data, f.body, f.point);
    const Mat3 rp = bodyRotation<double>(model, data, f.body);
    forwardKinematics<double>(model, data, qm);
    const Vec3 pm = bodyPointPosition<double>(model, data, f.body, f.point);
    const Mat3 rm = bodyRotation<double>(model, data, f.body);
    const Mat3 w = (rp - rm) / (2 * h) * ((rp + rm) / 2).transpose();  // skew(omega per unit dq)
    const Vec3 omega(w(2, 1), w(0, 2), w(1, 0));
    const double expected = -(f.force.dot((pp - pm) / (2 * h)) + f.moment.dot(omega));
    CHECK(tau1[k] - tau0[k] == doctest::Approx(expected).epsilon(1e-6));
  }
}

TEST_CASE("kinetic energy equals qd^T M qd / 2 and potential energy follows the centre of mass") {
  const Model model(randomModelSpec(13, 9));
  Data<double> data(model);
  std::mt19937 rng(9);
  const int n = model.nq();
  const Eigen::VectorXd q = randomVector(rng, n), qd = randomVector(rng, n);
  const Eigen::MatrixXd m = massMatrix<double>(model, data, q);
  forwardKinematics<double>(model, data, q, qd, Eigen::VectorXd::Zero(n));
  CHECK(kineticEnergy<double>(model, data) == doctest::Approx(0.5 * qd.dot(m * qd)).epsilon(1e-12));
  const Vec3 com = centerOfMass<double>(model, data);
  CHECK(potentialEnergy<double>(model, data) ==
        doctest::Approx(-model.totalMass() * model.gravity().dot(com)).epsilon(1e-12));
}
