// The crutch-gait human models: coordinate sets, mass and standing geometry of the reference subjects,
// dynamics consistency (inverse vs forward dynamics), planarity of the 2D model, crutch placement, and
// energy conservation of a passive 3D simulation.
#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <set>

#include "crutchgait/biomech/human_model.hpp"
#include "crutchgait/multibody.hpp"
#include "crutchgait/user_error.hpp"

using namespace crutchgait::biomech;
using namespace crutchgait::multibody;

namespace {

const Dimension kDimensions[] = {Dimension::D2, Dimension::D2_5, Dimension::D3};

Model buildModel(const std::string& subject, Dimension d, const HumanModelOptions& o = {}) {
  return Model(buildHumanModelSpec(referenceSubject(subject), d, CrutchOptions{}, o));
}

Eigen::VectorXd uniform(std::mt19937& rng, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd v(lower.size());
  for (int i = 0; i < v.size(); ++i) v[i] = lower[i] + u(rng) * (upper[i] - lower[i]);
  return v;
}

Eigen::VectorXd randomVector(std::mt19937& rng, int n, double scale) {
  return uniform(rng, Eigen::VectorXd::Constant(n, -scale), Eigen::VectorXd::Constant(n, scale));
}

std::set<std::string> coordinateNames(const Model& m) {
  std::set<std::string> names;
  for (const Coordinate& c : m.coordinates()) names.insert(c.name);
  return names;
}

std::set<std::string> bothSides(std::initializer_list<std::string> stems) {
  std::set<std::string> names;
  for (const std::string& s : stems) {
    names.insert(s + "_r");
    names.insert(s + "_l");
  }
  return names;
}

std::set<std::string> merged(std::set<std::string> a, const std::set<std::string>& b) {
  a.insert(b.begin(), b.end());
  return a;
}

double massWithoutCrutches(const Model& m) {
  double mass = 0.0;
  for (const BodySpec& b : m.bodies())
    if (b.name.rfind("crutch", 0) != 0) mass += b.mass;
  return mass;
}

}  // namespace

TEST_CASE("coordinate sets of the three variants (OpenSim names)") {
  const std::set<std::string> d2 =
      merged({"pelvis_tx", "pelvis_ty", "pelvis_tilt", "lumbar_extension"},
             bothSides({"hip_flexion", "knee_angle", "ankle_angle", "mtp_angle", "arm_flex", "elbow_flex"}));
  const std::set<std::string> d25 =
      merged(merged(d2, {"lumbar_bending", "lumbar_rotation"}), bothSides({"arm_add", "arm_rot", "pro_sup"}));
  const std::set<std::string> d3 = merged(merged(d25, {"pelvis_tz", "pelvis_list", "pelvis_rotation"}),
                                          bothSides({"hip_adduction", "hip_rotation", "subtalar_angle"}));
  const std::set<std::string> d3w = merged(d3, bothSides({"wrist_flex", "wrist_dev"}));
  CHECK(d2.size() == 16);
  CHECK(d25.size() == 24);
  CHECK(d3.size() == 33);
  CHECK(d3w.size() == 37);
  for (const std::string& subject : referenceSubjectNames()) {
    CHECK(coordinateNames(buildModel(subject, Dimension::D2)) == d2);
    CHECK(coordinateNames(buildModel(subject, Dimension::D2_5)) == d25);
    CHECK(coordinateNames(buildModel(subject, Dimension::D3)) == d3);
    CHECK(coordinateNames(buildModel(subject, Dimension::D3, HumanModelOptions{true})) == d3w);
  }
  // Every coordinate has a realistic, non-empty range containing its default.
  const Model m = buildModel("male_185cm_80kg", Dimension::D3, HumanModelOptions{true});
  for (const Coordinate& c : m.coordinates()) {
    INFO(c.name);
    CHECK(c.lower < c.upper);
    if (c.type == MotionType::Rotation) CHECK(c.upper - c.lower <= 3.14159265358979 * 1.5 + 1e-12);
  }
  CHECK(m.coordinates()[m.coordinateIndex("knee_angle_r")].upper < 0.2);  // knee flexion is negative
  CHECK(m.coordinates()[m.coordinateIndex("knee_angle_r")].lower < -1.5);
}

TEST_CASE("body masses add up to the subject mass; the crutches come on top") {
  for (const std::string& subject : referenceSubjectNames()) {
    const Subject s = referenceSubject(subject);
    for (const Dimension d : kDimensions) {
      const Model m = buildModel(subject, d);
      CHECK(massWithoutCrutches(m) == doctest::Approx(s.mass_kg).epsilon(1e-8));
      CHECK(m.totalMass() == doctest::Approx(s.mass_kg + 2 * 0.5).epsilon(1e-8));
      CHECK(m.numBodies() == 18);
    }
    MESSAGE(subject << ": segment masses [kg]");
    const Model m = buildModel(subject, Dimension::D3);
    for (const BodySpec& b : m.bodies()) MESSAGE("  " << b.name << " " << b.mass);
  }
}

TEST_CASE("default pose: feet on the ground, model as tall as the subject, plausible centre of mass") {
  for (const std::string& subject : referenceSubjectNames()) {
    const Subject s = referenceSubject(subject);
    for (const Dimension d : kDimensions) {
      const Model m = buildModel(subject, d);
      Data<double> data(m);
      const Eigen::VectorXd q = m.defaultConfiguration();
      CHECK(q.norm() == doctest::Approx(standingPelvisHeight(s)));  // all zero except pelvis_ty
      CHECK(q[m.coordinateIndex("pelvis_ty")] == standingPelvisHeight(s));
      forwardKinematics<double>(m, data, q);
      for (const std::string side : {"_r", "_l"})
        for (const std::string point : {"heel", "ball_med", "ball_lat", "toe"}) {
          const int p = m.pointIndex(point + side);
          INFO(point << side);
          CHECK(m.points()[p].radius >= 0.02);
          CHECK(m.points()[p].radius <= 0.035);
          CHECK(std::abs(pointPosition<double>(m, data, p).y() - m.points()[p].radius) < 1e-8);
        }
      const double stature = pointPosition<double>(m, data, m.pointIndex("vertex")).y();
      CHECK(stature == doctest::Approx(s.height_m).epsilon(1e-8));
      const Vec3 com = centerOfMass<double>(m, data);
      const double ratio = com.y() / s.height_m;
      CHECK(ratio > 0.54);
      CHECK(ratio < 0.58);
      CHECK(std::abs(com.z()) < 1e-12);  // left-right symmetric
      if (d == Dimension::D3) {
        // Centre of mass of the body alone (without the crutches).
        Vec3 sum = Vec3::Zero();
        double mass = 0.0;
        for (int b = 0; b < m.numBodies(); ++b) {
          const BodySpec& body = m.bodies()[b];
          if (body.name.rfind("crutch", 0) == 0) continue;
          sum += body.mass * bodyPointPosition<double>(m, data, b, body.com);
          mass += body.mass;
        }
        const double body_ratio = sum.y() / mass / s.height_m;
        CHECK(body_ratio > 0.54);
        CHECK(body_ratio < 0.58);
        MESSAGE(subject << ": stature " << stature << " m, pelvis height "
                        << q[m.coordinateIndex("pelvis_ty")] << " m, CoM height " << sum.y() / mass
                        << " m = " << body_ratio << " H (body), with crutches " << ratio << " H");
      }
    }
  }
}

TEST_CASE("inverse and forward dynamics agree (M qdd + h = tau) on all variants at random states") {
  std::mt19937 rng(2024);
  for (const std::string& subject : referenceSubjectNames())
    for (const Dimension d : kDimensions) {
      const Model m = buildModel(subject, d);
      Data<double> data(m);
      const int n = m.nq();
      for (int trial = 0; trial < 5; ++trial) {
        const Eigen::VectorXd q = uniform(rng, m.lowerBounds(), m.upperBounds());
        const Eigen::VectorXd qd = randomVector(rng, n, 2.0), qdd = randomVector(rng, n, 5.0);
        const Eigen::VectorXd tau = inverseDynamics<double>(m, data, q, qd, qdd);
        const Eigen::VectorXd h = inverseDynamics<double>(m, data, q, qd, Eigen::VectorXd::Zero(n));
        const Eigen::MatrixXd mass = massMatrix<double>(m, data, q);
        CHECK((mass * qdd + h - tau).norm() <= 1e-10 * (1.0 + tau.norm()));
        CHECK(mass.llt().info() == Eigen::Success);
        const Eigen::VectorXd back = forwardDynamics<double>(m, data, q, qd, tau);
        CHECK((back - qdd).norm() <= 1e-8 * (1.0 + qdd.norm()));
      }
    }
}

TEST_CASE("the 2D model is planar: every free axis stays parallel to world z") {
  std::mt19937 rng(7);
  for (const std::string& subject : referenceSubjectNames()) {
    const Model m = buildModel(subject, Dimension::D2);
    Data<double> data(m);
    forwardKinematics<double>(m, data, m.defaultConfiguration());
    std::vector<double> z0;
    for (int p = 0; p < static_cast<int>(m.points().size()); ++p)
      z0.push_back(pointPosition<double>(m, data, p).z());
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd q = uniform(rng, m.lowerBounds(), m.upperBounds());
      forwardKinematics<double>(m, data, q);
      for (int i = 0; i < m.numLinks(); ++i) {
        const Link& link = m.links()[i];
        if (link.coordinate < 0) continue;
        const Vec3 axis = data.world_rotation[i] * link.axis;
        INFO(m.coordinates()[link.coordinate].name);
        if (link.type == MotionType::Rotation)
          CHECK(axis.head<2>().norm() < 1e-12);
        else
          CHECK(std::abs(axis.z()) < 1e-12);
      }
      // Hence nothing moves sideways.
      for (int p = 0; p < static_cast<int>(m.points().size()); ++p)
        CHECK(std::abs(pointPosition<double>(m, data, p).z() - z0[p]) < 1e-12);
    }
    // The locked out-of-plane steps do not make the planar mass matrix singular.
    const Eigen::MatrixXd mass = massMatrix<double>(m, data, m.defaultConfiguration());
    CHECK(mass.llt().info() == Eigen::Success);
  }
}

TEST_CASE("2D crutch tips land 0.2-0.4 m from the midline; crutch geometry") {
  for (const std::string& subject : referenceSubjectNames()) {
    const Subject s = referenceSubject(subject);
    const Model m = buildModel(subject, Dimension::D2);
    Data<double> data(m);
    forwardKinematics<double>(m, data, m.defaultConfiguration());
    const Vec3 tip_r = pointPosition<double>(m, data, m.pointIndex("crutch_tip_r"));
    const Vec3 tip_l = pointPosition<double>(m, data, m.pointIndex("crutch_tip_l"));
    CHECK(tip_r.z() > 0.2);
    CHECK(tip_r.z() < 0.4);
    CHECK(tip_l.z() == doctest::Approx(-tip_r.z()));
    const Vec3 axis_r = pointPosition<double>(m, data, m.pointIndex("crutch_axis_r"));
    const Vec3 grip_r = pointPosition<double>(m, data, m.pointIndex("grip_r"));
    CHECK((axis_r - tip_r).norm() == doctest::Approx(0.4));
    const double length = defaultCrutchLength(s);
    CHECK((grip_r - tip_r).norm() + crutchTipRadius() == doctest::Approx(length));
    CHECK(length / s.height_m > 0.45);  // wrist height standing, ~0.48 H
    CHECK(length / s.height_m < 0.52);
    MESSAGE(subject << ": crutch length " << length << " m, 2D tip lateral distance " << tip_r.z() << " m");

    // With the elbow flexed by the shaft angle the shaft is vertical.
    Eigen::VectorXd q = m.defaultConfiguration();
    q[m.coordinateIndex("elbow_flex_r")] = crutchShaftAngle();
    forwardKinematics<double>(m, data, q);
    const Vec3 shaft = pointPosition<double>(m, data, m.pointIndex("grip_r")) -
                       pointPosition<double>(m, data, m.pointIndex("crutch_tip_r"));
    CHECK(std::abs(shaft.x()) < 1e-8 * shaft.norm());
  }
  // A given length is used as is.
  const ModelSpec spec =
      buildHumanModelSpec(referenceSubject("female_160cm_60kg"), Dimension::D3, CrutchOptions{0.9, 0.7, 0.3});
  const Model m(spec);
  CHECK(m.bodies()[m.bodyIndex("crutch_r")].mass == 0.7);
  const Vec3 tip = m.points()[m.pointIndex("crutch_tip_r")].location;
  const Vec3 axis = m.points()[m.pointIndex("crutch_axis_r")].location;
  CHECK(-tip.y() + crutchTipRadius() == doctest::Approx(0.9));
  CHECK(axis.y() - tip.y() == doctest::Approx(0.3));
}

TEST_CASE("energy is conserved in a passive 3D simulation (RK4, no contact, no damping, gravity on)") {
  const Model m = buildModel("female_160cm_60kg", Dimension::D3);
  Data<double> data(m);
  const int n = m.nq();
  std::mt19937 rng(11);
  Eigen::VectorXd q = m.defaultConfiguration() + randomVector(rng, n, 0.3);
  Eigen::VectorXd qd = randomVector(rng, n, 1.0);
  const Eigen::VectorXd tau = Eigen::VectorXd::Zero(n);
  auto energy = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv, double* kinetic = nullptr) {
    forwardKinematics<double>(m, data, qq, vv, Eigen::VectorXd::Zero(n));
    const double k = kineticEnergy<double>(m, data);
    if (kinetic) *kinetic = k;
    return k + potentialEnergy<double>(m, data);
  };
  auto acceleration = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv) {
    return forwardDynamics<double>(m, data, qq, vv, tau);
  };
  double kinetic0 = 0.0;
  const double e0 = energy(q, qd, &kinetic0);
  const double dt = 1e-3;
  double drift = 0.0, kinetic_max = kinetic0;
  for (int step = 0; step < 1000; ++step) {
    const Eigen::VectorXd k1q = qd, k1v = acceleration(q, qd);
    const Eigen::VectorXd k2q = qd + 0.5 * dt * k1v, k2v = acceleration(q + 0.5 * dt * k1q, k2q);
    const Eigen::VectorXd k3q = qd + 0.5 * dt * k2v, k3v = acceleration(q + 0.5 * dt * k2q, k3q);
    const Eigen::VectorXd k4q = qd + dt * k3v, k4v = acceleration(q + dt * k3q, k4q);
    q += dt / 6.0 * (k1q + 2 * k2q + 2 * k3q + k4q);
    qd += dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    double kinetic = 0.0;
    drift = std::max(drift, std::abs(energy(q, qd, &kinetic) - e0));
    kinetic_max = std::max(kinetic_max, kinetic);
  }
  // Tolerance: max |E(t) - E(0)| over the second below 1e-8 of the initial kinetic energy (the free fall
  // raises the kinetic energy a hundredfold; relative to that the bound would be far looser).
  const double relative = drift / kinetic0;
  MESSAGE("passive 3D, 1 s at dt = 1e-3: initial kinetic energy "
          << kinetic0 << " J, max kinetic " << kinetic_max << " J, max |E - E0| " << drift
          << " J = " << relative << " of the initial kinetic energy");
  CHECK(kinetic0 > 10.0);
  CHECK(relative < 1e-8);
}

TEST_CASE("reference subjects, dimension names and bad options give clear errors") {
  CHECK(referenceSubject("female_160cm_60kg").sex == Sex::Female);
  CHECK(referenceSubject("male_185cm_80kg").height_m == 1.85);
  CHECK_THROWS_WITH_AS(
      referenceSubject("male_185cm"),
      "subject: value 'male_185cm': expected a reference subject: 'female_160cm_60kg', 'male_185cm_80kg'",
      crutchgait::UserError);
  for (const Dimension d : kDimensions) CHECK(parseDimension(dimensionName(d)) == d);
  CHECK(parseDimension("2.5D") == Dimension::D2_5);
  CHECK_THROWS_WITH_AS(parseDimension("4d"), "dimension: value '4d': expected '2d', '2.5d' or '3d'",
                       crutchgait::UserError);
  const Subject s = referenceSubject("female_160cm_60kg");
  CHECK_THROWS_WITH_AS(buildHumanModelSpec(s, Dimension::D2, CrutchOptions{-0.1, 0.5, 0.4}),
                       doctest::Contains("length_m -0.1"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(buildHumanModelSpec(s, Dimension::D2, CrutchOptions{0.0, 0.0, 0.4}),
                       doctest::Contains("mass_kg 0"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(buildHumanModelSpec(s, Dimension::D2, CrutchOptions{0.8, 0.5, 0.9}),
                       doctest::Contains("axis_point_height_m 0.9"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(buildHumanModelSpec(s, Dimension::D2, CrutchOptions{}, HumanModelOptions{true}),
                       doctest::Contains("free_wrists"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(buildHumanModelSpec(Subject{"tiny", 0.3, 60.0, Sex::Male}, Dimension::D3),
                       doctest::Contains("subject 'tiny': height_m 0.3"), std::invalid_argument);
}
