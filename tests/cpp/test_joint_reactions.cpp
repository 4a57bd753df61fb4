// Joint reactions from the Newton-Euler recursion against an independent computation: for every joint,
// the Newton-Euler equations of each body of the child's subtree summed about the joint centre in the
// world (no recursion), on random trees (multi-step joints, locked steps, welds, frame offsets) and on the
// human models (welded wrists and crutches, and free wrists), with external forces.
#include <doctest/doctest.h>

#include <random>

#include "crutchgait/biomech/human_model.hpp"
#include "crutchgait/multibody.hpp"
#include "crutchgait/multibody/joint_reactions.hpp"
#include "crutchgait/testing/random_model.hpp"

using namespace crutchgait::multibody;
namespace biomech = crutchgait::biomech;

using crutchgait::testing::randomVector;

namespace {

bool descendsFrom(const Model& model, int body, int root) {
  for (std::string b = model.bodies()[body].name; b != "ground";) {
    if (b == model.bodies()[root].name) return true;
    for (const JointSpec& j : model.joints())
      if (j.child == b) b = j.parent;
  }
  return false;
}

/// Sum over the bodies of joint j's child subtree of (inertial force - gravity - external forces), the
/// moment about the joint centre: what the joint must apply to the subtree. World frame.
std::pair<Vec3, Vec3> subtreeBalance(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                     const Eigen::VectorXd& qdd,
                                     const std::vector<ExternalForce<double>>& ext, int j) {
  Data<double> data(model);
  forwardKinematics<double>(model, data, q, qd, qdd);  // accelerations without gravity
  const int child = model.bodyIndex(model.joints()[j].child);
  const Vec3 centre = bodyPointPosition<double>(model, data, child, model.joints()[j].location_in_child);
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  for (int b = 0; b < model.numBodies(); ++b) {
    if (!descendsFrom(model, b, child)) continue;
    const BodySpec& body = model.bodies()[b];
    const int link = model.bodyFrames()[b].link;
    const Vec3 x = bodyPointPosition<double>(model, data, b, body.com);
    const Vec3 ma = body.mass * (bodyPointAcceleration<double>(model, data, b, body.com) - model.gravity());
    const Mat3 r = bodyRotation<double>(model, data, b);
    const Mat3 inertia = r * body.inertia * r.transpose();
    const Vec3 w = data.world_rotation[link] * data.omega[link];
    const Vec3 alpha = data.world_rotation[link] * data.alpha[link];
    force += ma;
    moment += inertia * alpha + w.cross(inertia * w) + (x - centre).cross(ma);
  }
  for (const ExternalForce<double>& e : ext) {
    if (!descendsFrom(model, e.body, child)) continue;
    const Vec3 p = bodyPointPosition<double>(model, data, e.body, e.point);
    force -= e.force;
    moment -= (p - centre).cross(e.force) + e.moment;
  }
  return {force, moment};
}

std::vector<ExternalForce<double>> randomLoads(const Model& model, std::mt19937& rng) {
  std::vector<ExternalForce<double>> out;
  for (int b = 0; b < model.numBodies(); b += 2)
    out.push_back({b, randomVector(rng, 3, 0.2), randomVector(rng, 3, 300.0), randomVector(rng, 3, 5.0)});
  return out;
}

void checkAgainstBodySums(const Model& model, unsigned seed) {
  std::mt19937 rng(seed);
  const int n = model.nq();
  Eigen::VectorXd q = randomVector(rng, n), qd = randomVector(rng, n, 2.0), qdd = randomVector(rng, n, 5.0);
  q = q.cwiseMax(model.lowerBounds()).cwiseMin(model.upperBounds());
  const std::vector<ExternalForce<double>> ext = randomLoads(model, rng);
  Data<double> data(model);
  const Eigen::VectorXd tau = inverseDynamics<double>(model, data, q, qd, qdd, ext);
  const std::vector<JointReaction<double>> reactions = jointReactions<double>(model, data, ext);
  REQUIRE(reactions.size() == model.joints().size());
  for (size_t j = 0; j < reactions.size(); ++j) {
    const auto [force, moment] = subtreeBalance(model, q, qd, qdd, ext, static_cast<int>(j));
    INFO(model.name() << " joint " << model.joints()[j].name);
    CHECK((reactions[j].force - force).norm() < 1e-9 * (1.0 + force.norm()));
    CHECK((reactions[j].moment - moment).norm() < 1e-9 * (1.0 + moment.norm()));
    const int child = model.bodyIndex(model.joints()[j].child);
    forwardKinematics<double>(model, data, q);
    const Vec3 centre = bodyPointPosition<double>(model, data, child, model.joints()[j].location_in_child);
    CHECK((reactions[j].centre - centre).norm() < 1e-12);
    CHECK((reactions[j].child_rotation - bodyRotation<double>(model, data, child)).norm() < 1e-12);
  }
  // A hinge's moment about its axis is the generalized force of its coordinate (the actuator's torque is
  // part of the joint's load).
  inverseDynamics<double>(model, data, q, qd, qdd, ext);
  for (size_t j = 0; j < reactions.size(); ++j) {
    const JointSpec& spec = model.joints()[j];
    if (spec.steps.size() != 1 || spec.steps[0].coordinate.empty() ||
        spec.steps[0].type != MotionType::Rotation)
      continue;
    const int coordinate = model.coordinateIndex(spec.steps[0].coordinate);
    int link = 0;
    while (model.links()[link].coordinate != coordinate) ++link;
    const Vec3 axis = data.world_rotation[link] * model.links()[link].axis;
    INFO(model.name() << " hinge " << spec.name);
    CHECK(axis.dot(reactions[j].moment) == doctest::Approx(tau[coordinate]).epsilon(1e-9));
  }
}

}  // namespace

TEST_CASE("joint reactions equal the summed Newton-Euler equations of each child subtree: random trees") {
  for (unsigned seed = 1; seed <= 6; ++seed)
    checkAgainstBodySums(Model(crutchgait::testing::randomModelSpec(seed, 12)), seed);
}

TEST_CASE("joint reactions equal the summed Newton-Euler equations of each child subtree: human models") {
  const biomech::Subject subject = biomech::referenceSubject("female_160cm_60kg");
  for (biomech::Dimension d : {biomech::Dimension::D2, biomech::Dimension::D2_5, biomech::Dimension::D3}) {
    const Model model(biomech::buildHumanModelSpec(subject, d));
    // Every joint the clinical questions of crutch gait ask about is a joint of every model.
    for (const char* joint : {"crutch_grip", "wrist", "elbow", "shoulder", "hip", "knee", "ankle", "mtp"})
      for (const char* side : {"_r", "_l"}) CHECK_NOTHROW(model.jointIndex(std::string(joint) + side));
    CHECK_NOTHROW(model.jointIndex("back"));  // lumbar
    checkAgainstBodySums(model, 11);
  }
  biomech::HumanModelOptions free_wrists;
  free_wrists.free_wrists = true;
  checkAgainstBodySums(Model(biomech::buildHumanModelSpec(subject, biomech::Dimension::D3, {}, free_wrists)),
                       12);
}

TEST_CASE("a standing model's joints carry the weight of the bodies below them") {
  // No motion, the body hanging from the pelvis joint: the pelvis joint carries the whole weight, the
  // crutch grips a crutch's weight (welded to the hand, itself welded to the forearm in 2D).
  const Model model(
      biomech::buildHumanModelSpec(biomech::referenceSubject("female_160cm_60kg"), biomech::Dimension::D2));
  Data<double> data(model);
  const Eigen::VectorXd q = model.defaultConfiguration(), zero = Eigen::VectorXd::Zero(model.nq());
  inverseDynamics<double>(model, data, q, zero, zero);
  const std::vector<JointReaction<double>> reactions = jointReactions<double>(model, data);
  const double g = -model.gravity().y();
  const auto weightOn = [&](const std::string& joint) { return reactions[model.jointIndex(joint)].force; };
  CHECK(weightOn("ground_pelvis").y() == doctest::Approx(model.totalMass() * g).epsilon(1e-12));
  const double crutch = model.bodies()[model.bodyIndex("crutch_r")].mass;
  CHECK((weightOn("crutch_grip_r") - Vec3(0.0, crutch * g, 0.0)).norm() < 1e-12);
}
