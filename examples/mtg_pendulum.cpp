// Teaching example 1: an MTG-actuated pendulum, and how each MTG parameter changes the optimal motion.
//
// The pendulum: the straight right leg (thigh, shank, foot welded together) of the 185 cm / 80 kg reference
// subject swinging about the hip — a straight-leg raise. One flexor/extensor muscle-torque-generator (MTG)
// pair from the shipped Gymnast set (models/mtg/gymnast_whole_body.toml) drives it, with the set's own
// passive curves (the hip extensors' passive torque rises steeply past ~60° of flexion).
// Problem: hanging at rest -> at rest at 1.35 rad (77°) of flexion, free final time T, minimising
// T + w·∫(a_flex² + a_ext²) dt: a trade-off between speed and effort.
// Run: example_mtg_pendulum [--check] [--csv FILE]   (--csv writes the baseline trajectory)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "crutchgait/biomech/human_model.hpp"
#include "crutchgait/biomech/mtg.hpp"
#include "crutchgait/multibody.hpp"
#include "crutchgait/nlp/ocp_solver.hpp"
#include "example_support.hpp"

using namespace crutchgait;
namespace bio = crutchgait::biomech;
namespace mb = crutchgait::multibody;
using ocp::Bounds;
using Seg = bio::DeLevaSegment;

constexpr double kTarget = 1.35;       // final hip flexion [rad]
constexpr double kEffortWeight = 6.0;  // w [s per unit activation²·s]: larger = slower, gentler swings
const std::string kCoordinate = "hip_flexion_r";

// ---- 1. The multibody model: a 1-DOF ModelSpec. Frames: y up, x forward, z right; each body frame sits at
// its upper joint. The thigh hangs from a hinge on the ground (pelvis fixed): rotating about +z swings it
// forward, so + = hip flexion as in OpenSim. Shank and foot hang on welds (joints without steps).
mb::Model buildLegPendulum(const bio::Subject& s) {
  auto seg = [&](Seg g) { return bio::segmentParameters(g, s.sex, s.height_m, s.mass_kg); };
  mb::ModelSpec spec;
  auto add = [&](Seg g, const std::string& parent, double joint_y, mb::Vec3 com,
                 const std::string& coordinate) {
    mb::BodySpec b;  // de Leva: sagittal = front-back axis (x), longitudinal (y), transverse = left-right (z)
    b.name = seg(g).name, b.mass = seg(g).mass, b.com = com;
    b.inertia = mb::Vec3(seg(g).inertia_sagittal, seg(g).inertia_longitudinal, seg(g).inertia_transverse)
                    .asDiagonal();
    mb::JointSpec j;
    j.name = b.name + "_joint", j.parent = parent, j.child = b.name,
    j.location_in_parent = mb::Vec3(0, joint_y, 0);
    if (!coordinate.empty())
      j.steps = {{mb::MotionType::Rotation, mb::Vec3::UnitZ(), coordinate, 0, 0, -0.5, 2.0}};
    spec.bodies.push_back(b), spec.joints.push_back(j);
  };
  const double ankle_height = 0.039 * s.height_m, heel_behind_ankle = (6.0 / 180.0) * s.height_m;
  add(Seg::Thigh, "ground", 0, {0, -seg(Seg::Thigh).com_from_origin, 0}, kCoordinate);  // origin: hip
  add(Seg::ShankToAnkle, spec.bodies[0].name, -seg(Seg::Thigh).length,                  // origin: knee
      {0, -seg(Seg::ShankToAnkle).com_from_origin, 0}, "");
  add(Seg::Foot, spec.bodies[1].name, -seg(Seg::ShankToAnkle).length,  // origin: heel
      {seg(Seg::Foot).com_from_origin - heel_behind_ankle, -0.5 * ankle_height, 0}, "");
  return mb::Model(spec);
}

// ---- 2. The optimal control problem. States q, qd (+ the activations with activation dynamics); controls
// the activations a (or the neural excitations u). Dynamics in implicit form, as the gait problems use:
// the engine adds the controls der(q), der(qd), ... and we write residuals that must vanish:
//   der(q) − qd = 0,   τ_ID(q, qd, der(qd)) − τ_MTG(a, q, qd) = 0,   der(a) − ȧ(u, a) = 0,
// with τ_ID the multibody inverse dynamics, taped through CppAD like every other function here.
struct Swing {
  nlp::OcpResult result;
  double peak_flex = 0, peak_ext = 0, peak_velocity = 0, id_error = 0, replay_error = 0;
};

Swing solveSwing(const mb::Model& model, const bio::MtgPair& pair, bool act_dyn) {
  ocp::Problem problem;
  ocp::Phase& ph = problem.addPhase("swing");
  ph.setFinalTime({0.05, 2.0});  // free final time (t0 = 0)
  // addState(name, path bounds, initial bounds, final bounds)
  ph.addState("q", {-0.5, 2.0}, Bounds::fixed(0.0), Bounds::fixed(kTarget));
  ph.addState("qd", {-20, 20}, Bounds::fixed(0.0), Bounds::fixed(0.0));
  if (act_dyn)
    ph.addState("a_flex", {0, 1}, Bounds::fixed(0.0)), ph.addState("a_ext", {0, 1}, Bounds::fixed(0.0));
  const std::string c = act_dyn ? "u_" : "a_";
  ph.addControl(c + "flex", {0, 1}), ph.addControl(c + "ext", {0, 1});
  std::vector<std::string> residuals = {"velocity", "torque"};
  if (act_dyn) residuals.insert(residuals.end(), {"act_flex", "act_ext"});
  const bio::ActivationDynamics act;  // 50 ms / 50 ms (RBDL)
  // A generic lambda: the engine instantiates it with CppAD's scalar and records it once on a tape.
  auto dynamics = [&model, pair, act, act_dyn](const auto& in, const auto& xdot, auto& r) {
    using S = std::decay_t<decltype(in.t)>;
    const S a_flex = act_dyn ? in.x[2] : in.u[0], a_ext = act_dyn ? in.x[3] : in.u[1];
    const S tau_mtg = bio::mtgTorque(pair, a_flex, a_ext, in.x[0], in.x[1]).total;
    mb::Data<S> data(model);  // workspace; allocated only while taping
    r[0] = xdot[0] - in.x[1];
    r[1] = mb::inverseDynamics<S>(model, data, in.x.head(1), in.x.segment(1, 1), xdot.segment(1, 1))[0] -
           tau_mtg;
    if (act_dyn) {
      r[2] = xdot[2] - bio::activationRate(act, in.u[0], in.x[2]);
      r[3] = xdot[3] - bio::activationRate(act, in.u[1], in.x[3]);
    }
  };
  ph.setImplicitDynamics(residuals, dynamics, Bounds{-5000, 5000});  // bounds of the der() controls
  ph.addIntegral("effort", [](const auto& in) { return in.u.head(2).squaredNorm(); }, kEffortWeight);
  problem.addMayer("time", [](const auto& e) { return e.phase(0).tf; });

  // ---- 3. Mesh, scaling, solve. 10 LGR intervals of degree 3: coarse, but enough for a smooth swing.
  // The der() controls share one wide bound, so tell the scaling their typical sizes instead.
  nlp::OcpSolveOptions options;
  auto& magnitudes = options.transcription.scaling.variable_magnitudes;
  magnitudes = {{"der(q)", 10.0}, {"der(qd)", 50.0}};
  if (act_dyn) magnitudes["der(a_flex)"] = magnitudes["der(a_ext)"] = 10.0;  // unknown names are errors
  options.transcription.scaling.constraint_magnitudes = {{"torque", 10.0}};
  options.solver.ipopt.set("tol", 1e-8);
  Swing out{nlp::solveOcp(problem, {transcription::Mesh::uniform(10, 3)}, {}, options)};

  // ---- 4. Reading the result: states at the nodes, controls at the collocation points, by name.
  const nlp::PhaseSolution& s = out.result.phases[0];
  const int k = act_dyn ? s.stateColumn("a_flex") : s.controlColumn("a_flex");
  const Eigen::MatrixXd& activations = act_dyn ? s.states : s.controls;
  out.peak_flex = activations.col(k).maxCoeff(), out.peak_ext = activations.col(k + 1).maxCoeff();
  out.peak_velocity = s.states.col(s.stateColumn("qd")).cwiseAbs().maxCoeff();
  // Independent checks in plain doubles (no tape): (a) inverse dynamics of the solution = MTG torque at
  // every collocation node; (b) replaying the optimal controls in a forward simulation (RK4 on forward
  // dynamics) lands on the target, i.e. the discrete solution is a real motion of the model.
  mb::Data<double> data(model);
  auto torque = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
    const Eigen::VectorXd a = (act_dyn ? x.segment(2, 2) : u.head(2)).cwiseMax(0.0).cwiseMin(1.0);
    return Eigen::VectorXd::Constant(1, bio::mtgTorque(pair, a[0], a[1], x[0], x[1]).total);
  };
  for (int j = 0; j < s.controls.rows(); ++j) {
    const Eigen::VectorXd x = s.states.row(j), u = s.controls.row(j);
    const Eigen::VectorXd qdd = u.segment(s.controlColumn("der(qd)"), 1);
    const double id = mb::inverseDynamics<double>(model, data, x.head(1), x.segment(1, 1), qdd)[0];
    out.id_error = std::max(out.id_error, std::abs(id - torque(x, u)[0]));
  }
  auto rate = [&](double t, const Eigen::VectorXd& x) {
    const Eigen::VectorXd u = s.controlAt(t);
    Eigen::VectorXd dx(x.size());
    dx << x[1], mb::forwardDynamics<double>(model, data, x.head(1), x.segment(1, 1), torque(x, u))[0];
    if (act_dyn) dx.tail(2) << bio::activationRate(act, u[0], x[2]), bio::activationRate(act, u[1], x[3]);
    return dx;
  };
  Eigen::VectorXd x = s.states.row(0);
  const double h = s.tf / 2000;
  for (double t = 0; t < s.tf - h / 2; t += h) {
    const Eigen::VectorXd k1 = rate(t, x), k2 = rate(t + h / 2, x + h / 2 * k1);
    const Eigen::VectorXd k3 = rate(t + h / 2, x + h / 2 * k2), k4 = rate(t + h, x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  out.replay_error = std::abs(x[0] - kTarget);
  return out;
}

// ---- 5. The parameter study: each case edits one MTG parameter of the baseline pair and re-solves.
struct Case {
  std::string parameter, value;
  std::function<void(bio::MtgPair&)> edit;
  bool activation_dynamics = false;
};

void scaleOmegaMax(bio::MtgGenerator& g, double f) {  // the curve's derived constants need makeVelocityCurve
  g.velocity = bio::makeVelocityCurve(g.velocity.omega_max * f, g.velocity.tv_half, g.velocity.tv_ecc);
}

void weakenFlexor(bio::MtgPair& p, double factor) {  // the weakness API a patient file goes through
  std::vector<bio::MtgPair> pairs{p};
  bio::applyWeakness(pairs, {{kCoordinate + ":flexion", factor}});
  p = pairs[0];
}

int main(int argc, char** argv) {
  const examples::Arguments args(argc, argv);
  const bio::Subject subject = bio::referenceSubject("male_185cm_80kg");
  const mb::Model model = buildLegPendulum(subject);
  // The library's loader scales the set to the subject. Without a limit-torque set the pair uses the
  // generators' own passive curves (plus 0.1 N·m·s/rad damping).
  const bio::MtgSet gymnast = bio::loadMtgSet(CRUTCHGAIT_MODELS_DIR "/mtg/gymnast_whole_body.toml",
                                              {subject.mass_kg, subject.height_m});
  const bio::MtgPair base = bio::assembleMtgPairs({kCoordinate}, {&gymnast}, nullptr).at(0);
  const std::vector<Case> cases = {
      {"baseline", "-", [](bio::MtgPair&) {}},
      {"flexor tau_max", "x0.7", [](bio::MtgPair& p) { weakenFlexor(p, 0.7); }},
      {"flexor tau_max", "x0.4", [](bio::MtgPair& p) { weakenFlexor(p, 0.4); }},
      {"omega_max (both)", "x0.5",
       [](bio::MtgPair& p) { scaleOmegaMax(p.positive, 0.5), scaleOmegaMax(p.negative, 0.5); }},
      {"flexor angle width", "sigma x0.5", [](bio::MtgPair& p) { p.positive.active.width *= 0.5; }},
      {"flexor peak angle", "0.73->0 rad", [](bio::MtgPair& p) { p.positive.active.peak = 0.0; }},
      {"extensor passive", "stiffness x3", [](bio::MtgPair& p) { p.negative.passive.torque_at_one *= 3.0; }},
      {"activation dyn.", "off->50 ms", [](bio::MtgPair&) {}, true},
  };
  std::printf("%-18s %-12s %-8s %4s %9s %7s %7s %7s %8s %8s %8s\n", "parameter", "value", "status", "iter",
              "objective", "a_flex", "a_ext", "T [s]", "qd_max", "ID err", "replay");
  std::vector<Swing> runs;
  for (const Case& c : cases) {
    bio::MtgPair pair = base;
    c.edit(pair);
    const Swing& r = runs.emplace_back(solveSwing(model, pair, c.activation_dynamics));
    std::printf("%-18s %-12s %-8s %4d %9.5f %7.4f %7.4f %7.4f %8.3f %8.1e %8.1e\n", c.parameter.c_str(),
                c.value.c_str(), r.result.status_text.c_str(), r.result.iterations, r.result.objective,
                r.peak_flex, r.peak_ext, r.result.phases[0].tf, r.peak_velocity, r.id_error, r.replay_error);
  }
  if (!args.csv.empty()) examples::writeCsv(runs[0].result.phases[0], args.csv);  // the baseline
  if (!args.check) return 0;

  // ---- 6. Checks that cannot be faked: optimality, physics, and trends that follow from the problem.
  examples::Checks checks;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string name = cases[i].parameter + " " + cases[i].value + ": ";
    const Swing& r = runs[i];
    checks.expect(r.result.status_text == "optimal", name + "status " + r.result.status_text);
    checks.expect(r.id_error < 1e-4, name + "inverse dynamics != MTG torque (N·m)");
    checks.expect(r.replay_error < 0.02, name + "the replayed controls miss the target by > 0.02 rad");
  }
  // A weaker or narrower flexor, or activation dynamics (with equal time constants a is a low-pass filter
  // of u, so ∫a² ≤ ∫u²): every motion costs at least as much as before, so the optimum cannot drop.
  const auto J = [&](int i) { return runs[i].result.objective; };
  checks.expect(J(1) > J(0) && J(2) > J(1) && J(4) > J(0) && J(7) > J(0),
                "objective must rise (cases 1, 2, 4, 7)");
  // Weakness: the flexor works harder and the swing gets slower.
  const auto T = [&](int i) { return runs[i].result.phases[0].tf; };
  checks.expect(runs[2].peak_flex > runs[1].peak_flex && runs[1].peak_flex > runs[0].peak_flex,
                "weaker flexor: peak flexor activation must rise");
  checks.expect(T(2) > T(1) && T(1) > T(0), "weaker flexor: the swing must get slower");
  // A lower omega_max loses torque at speed: the optimal swing is slower.
  checks.expect(runs[3].peak_velocity < runs[0].peak_velocity, "lower omega_max: peak velocity must drop");
  return checks.exitCode();
}
