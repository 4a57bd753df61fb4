// Teaching example 2: a planar HAT (head-arms-trunk) on legs, standing up from a half squat.
//
// Model: feet welded to the ground, both legs lumped into one (double mass and inertia), a rigid HAT
// (trunk + head + hanging arms, welded together) on top: 3 degrees of freedom, OpenSim names and signs
// (ankle_angle + dorsiflexion, knee_angle + extension, hip_flexion + flexion). Segment parameters: de Leva
// for the 185 cm / 80 kg reference subject. Torque-driven: one joint torque per coordinate.
// Problem: from a half squat at rest to upright standing at rest in 1.2 s, minimising Σ(τ/100 N·m)² with the
// joint ranges as state bounds and the centre of mass kept over the foot (balance).
// Run: example_hat_2d [--check] [--csv FILE]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "crutchgait/biomech/anthropometry.hpp"
#include "crutchgait/biomech/human_model.hpp"
#include "crutchgait/multibody.hpp"
#include "crutchgait/nlp/ocp_solver.hpp"
#include "example_support.hpp"

using namespace crutchgait;
namespace bio = crutchgait::biomech;
namespace mb = crutchgait::multibody;
using ocp::Bounds;
using Seg = bio::DeLevaSegment;

const std::vector<std::string> kJoints = {"ankle_angle", "knee_angle", "hip_flexion"};
const Eigen::Vector3d kSquat(0.40, -1.30, 1.50);  // half squat [rad]: 23° dorsiflexion, 74°/86° flexion
constexpr double kDuration = 1.2;                 // s
constexpr double kTorqueScale = 100.0;            // N·m: the objective is Σ(τ/100)²

// ---- 1. The model. Every body frame sits at its proximal (lower) joint, y along the segment when upright.
// `com_y` is the centre of mass along the body's y axis; a body without a coordinate is welded.
struct Builder {
  bio::Subject s;
  mb::ModelSpec spec;
  void add(const std::string& name, Seg seg, double count, double com_y, const std::string& parent,
           double joint_y, const std::string& coordinate = "", double lower = 0, double upper = 0) {
    const auto p = bio::segmentParameters(seg, s.sex, s.height_m, s.mass_kg);
    mb::BodySpec b;
    b.name = name, b.mass = count * p.mass, b.com = mb::Vec3(0, com_y, 0);
    b.inertia =
        count * mb::Vec3(p.inertia_sagittal, p.inertia_longitudinal, p.inertia_transverse).asDiagonal();
    mb::JointSpec j;
    j.name = name + "_joint", j.parent = parent, j.child = name,
    j.location_in_parent = mb::Vec3(0, joint_y, 0);
    if (!coordinate.empty()) {  // rotation about −z: + tilts the child forward (x) for all three joints
      mb::JointStepSpec step;
      step.axis = -mb::Vec3::UnitZ(), step.coordinate = coordinate, step.lower = lower, step.upper = upper;
      j.steps = {step};
    }
    spec.bodies.push_back(b), spec.joints.push_back(j);
  }
  double length(Seg seg) const { return bio::segmentParameters(seg, s.sex, s.height_m, s.mass_kg).length; }
  double com(Seg seg) const {
    return bio::segmentParameters(seg, s.sex, s.height_m, s.mass_kg).com_from_origin;
  }
};

mb::Model buildHatModel(const bio::Subject& subject, double& heel_x, double& toe_x) {
  Builder m{subject, {}};
  const double ankle_height = 0.039 * subject.height_m, shank = m.length(Seg::ShankToAnkle);
  const double thigh = m.length(Seg::Thigh), trunk = m.length(Seg::TrunkFromCervicale);
  heel_x = -(6.0 / 180.0) * subject.height_m,
  toe_x = heel_x + m.length(Seg::Foot);                                      // support, ankle at x = 0
  m.add("feet", Seg::Foot, 2, -0.5 * ankle_height, "ground", ankle_height);  // welded to the ground
  m.spec.bodies.back().com.x() = heel_x + m.com(Seg::Foot);
  m.add("shanks", Seg::ShankToAnkle, 2, shank - m.com(Seg::ShankToAnkle), "feet", 0, "ankle_angle", -0.7,
        0.7);
  m.add("thighs", Seg::Thigh, 2, thigh - m.com(Seg::Thigh), "shanks", shank, "knee_angle", -2.1, 0.05);
  m.add("trunk", Seg::TrunkFromCervicale, 1, trunk - m.com(Seg::TrunkFromCervicale), "thighs", thigh,
        "hip_flexion", -0.5, 2.0);
  m.add("head", Seg::HeadToCervicale, 1, m.length(Seg::HeadToCervicale) - m.com(Seg::HeadToCervicale),
        "trunk", trunk);
  m.add("upper_arms", Seg::UpperArm, 2, -m.com(Seg::UpperArm), "trunk", trunk);  // hanging from the shoulders
  m.add("forearms", Seg::Forearm, 2, -m.com(Seg::Forearm), "upper_arms", -m.length(Seg::UpperArm));
  m.add("hands", Seg::Hand, 2, -m.com(Seg::Hand), "forearms", -m.length(Seg::Forearm));
  return mb::Model(m.spec);
}

template <class S>
S comForward(const mb::Model& model, const mb::VectorX<S>& q) {  // horizontal CoM position [m]
  mb::Data<S> data(model);
  mb::forwardKinematics<S>(model, data, q);
  return mb::centerOfMass(model, data).x();
}

int main(int argc, char** argv) {
  const examples::Arguments args(argc, argv);
  double heel_x = 0, toe_x = 0;
  const bio::Subject subject = bio::referenceSubject("male_185cm_80kg");
  const mb::Model model = buildHatModel(subject, heel_x, toe_x);
  const double head_length =
      bio::segmentParameters(Seg::HeadToCervicale, subject.sex, subject.height_m, subject.mass_kg).length;

  // ---- 2. The problem. States: the 3 angles (ranges from the model) and velocities; controls: the joint
  // torques. Implicit dynamics: the engine adds the controls der(q), der(qd); the residuals say
  // der(q) = qd and inverse dynamics(q, qd, der(qd)) = τ, i.e. the torques produce the motion.
  ocp::Problem problem;
  ocp::Phase& ph = problem.addPhase("stand_up");
  ph.setFinalTime(Bounds::fixed(kDuration));
  for (int i = 0; i < 3; ++i) {  // squat at rest -> upright (all angles 0) at rest
    const auto& c = model.coordinates()[i];
    if (c.name != kJoints[i]) throw std::logic_error("coordinate order: " + c.name + " vs " + kJoints[i]);
    ph.addState(c.name, {c.lower, c.upper}, Bounds::fixed(kSquat[i]), Bounds::fixed(0.0));
  }
  for (int i = 0; i < 3; ++i)
    ph.addState(kJoints[i] + "_speed", {-10, 10}, Bounds::fixed(0), Bounds::fixed(0));
  for (int i = 0; i < 3; ++i) ph.addControl(kJoints[i] + "_torque", {-400, 400});
  ph.setImplicitDynamics(
      {"velocity_ankle", "velocity_knee", "velocity_hip", "torque_ankle", "torque_knee", "torque_hip"},
      [&model](const auto& in, const auto& xdot, auto& r) {
        using S = std::decay_t<decltype(in.t)>;
        mb::Data<S> data(model);  // allocated only while taping
        const mb::VectorX<S> q = in.x.head(3), qd = in.x.tail(3), qdd = xdot.tail(3);
        r.head(3) = xdot.head(3) - qd;
        r.tail(3) = mb::inverseDynamics<S>(model, data, q, qd, qdd) - in.u.head(3);
      },
      Bounds{-200, 200});
  // Balance: the whole-body CoM stays between heel and toe (with welded feet nothing else would enforce it).
  ph.addPathConstraint("com_over_foot", {heel_x, toe_x}, [&model](const auto& in) {
    return comForward(model, mb::VectorX<decltype(in.t)>(in.x.head(3)));
  });
  // Objective: torque effort, plus a small acceleration penalty that keeps the coarse mesh smooth.
  ph.addIntegral("torque_effort", [](const auto& in) { return (in.u.head(3) / kTorqueScale).squaredNorm(); });
  ph.addIntegral("acceleration", [](const auto& in) { return in.u.tail(3).squaredNorm(); }, 1e-4);

  // ---- 3. Mesh and solve: 12 intervals of degree 3. Scaling: typical sizes for the derivative controls
  // (they share one wide bound) and the torque residuals.
  nlp::OcpSolveOptions options;
  for (const auto& j : kJoints) {
    options.transcription.scaling.variable_magnitudes["der(" + j + ")"] = 3.0;
    options.transcription.scaling.variable_magnitudes["der(" + j + "_speed)"] = 20.0;
  }
  for (const char* j : {"torque_ankle", "torque_knee", "torque_hip"})
    options.transcription.scaling.constraint_magnitudes[j] = 100.0;
  options.solver.ipopt.set("tol", 1e-8);
  const nlp::OcpResult r = nlp::solveOcp(problem, {transcription::Mesh::uniform(12, 3)}, {}, options);

  // ---- 4. Reading the result.
  const nlp::PhaseSolution& s = r.phases[0];
  std::printf("status %s, %d iterations, %.2f s (NLP evaluations %.2f s), %d variables\n",
              r.status_text.c_str(), r.iterations, r.nlp.timing.total, r.nlp.timing.nlp_evaluation,
              r.variables);
  std::printf("objective %.6f =", r.objective);
  for (const auto& t : r.objective_terms) std::printf(" %s %.6f", t.name.c_str(), t.value);
  std::printf("\npeak |torque| [N·m]:");
  for (int i = 0; i < 3; ++i)
    std::printf(" %s %.1f", kJoints[i].c_str(),
                s.controls.col(s.controlColumn(kJoints[i] + "_torque")).cwiseAbs().maxCoeff());
  const Eigen::VectorXd q_end = s.states.row(s.time.size() - 1).head(3), q0 = s.states.row(0).head(3);
  std::printf("\nCoM forward: start %.3f m, end %.3f m (foot %.3f..%.3f m); max violation %.1e\n",
              comForward<double>(model, q0), comForward<double>(model, q_end), heel_x, toe_x,
              r.max_violation);
  if (!args.csv.empty()) examples::writeCsv(s, args.csv);
  if (!args.check) return 0;

  // ---- 5. Checks: optimal; the end posture from the kinematics (vertex of the head at full stature, above
  // the ankle; start in a squat); the torques reproduce the motion: inverse dynamics of the solution equals
  // them, and a second algorithm (forward dynamics, CRBA) maps them back to the accelerations.
  examples::Checks checks;
  checks.expect(r.status_text == "optimal", "status is not optimal");
  mb::Data<double> data(model);
  auto vertex = [&](const Eigen::VectorXd& q) {  // top of the head
    mb::forwardKinematics<double>(model, data, q);
    return mb::bodyPointPosition<double>(model, data, model.bodyIndex("head"), mb::Vec3(0, head_length, 0));
  };
  std::printf("head vertex: start %.3f m, end %.3f m high (stature %.3f m)\n", vertex(q0).y(),
              vertex(q_end).y(), subject.height_m);
  checks.expect(
      std::abs(vertex(q_end).y() / subject.height_m - 1) < 0.03 && std::abs(vertex(q_end).x()) < 1e-6,
      "end posture: not standing upright at full height");
  checks.expect(vertex(q0).y() < 0.85 * subject.height_m, "start posture is not a squat");
  checks.expect(s.states.row(s.time.size() - 1).tail(3).norm() < 1e-6, "not at rest at the end");
  double id_error = 0, fd_error = 0, com_margin = 1e9;
  const int qdd_col = s.controlColumn("der(ankle_angle_speed)");
  for (int j = 0; j < s.controls.rows(); ++j) {
    const Eigen::VectorXd q = s.states.row(j).head(3), qd = s.states.row(j).tail(3);
    const Eigen::VectorXd tau = s.controls.row(j).head(3), qdd = s.controls.row(j).segment(qdd_col, 3);
    id_error = std::max(id_error,
                        (mb::inverseDynamics<double>(model, data, q, qd, qdd) - tau).cwiseAbs().maxCoeff());
    fd_error = std::max(fd_error,
                        (mb::forwardDynamics<double>(model, data, q, qd, tau) - qdd).cwiseAbs().maxCoeff());
    const double x = comForward<double>(model, q);
    com_margin = std::min({com_margin, x - heel_x, toe_x - x});
  }
  std::printf(
      "ID torques vs actuator torques: max error %.1e N·m; forward dynamics vs accelerations: %.1e rad/s²\n",
      id_error, fd_error);
  checks.expect(id_error < 1e-4, "inverse dynamics of the solution != actuator torques");
  checks.expect(fd_error < 1e-5, "forward dynamics of the actuator torques != solution accelerations");
  checks.expect(com_margin > -1e-6, "centre of mass left the foot");
  return checks.exitCode();
}
