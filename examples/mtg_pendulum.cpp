// Teaching example 1: an MTG-actuated pendulum, and how each MTG parameter changes the optimal motion.
//
// The pendulum is the straight right leg (thigh, shank and foot welded together) of the 185 cm / 80 kg
// reference subject, swinging about the hip: a straight-leg raise. One flexor/extensor muscle-torque-
// generator (MTG) pair from the shipped Gymnast set (models/mtg/gymnast_whole_body.toml) drives it, with the
// set's own passive curves (the hip extensors' passive torque rises steeply past ~60° of flexion).
// The optimal control problem: start hanging at rest, end at rest at 1.35 rad (77°) of flexion, free final
// time, minimise  T + w·∫(a_flex² + a_ext²) dt  (a trade-off between speed and effort).
// Run: example_mtg_pendulum [--check] [--csv FILE]   (--csv writes the baseline trajectory)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "crutchgait/biomech/anthropometry.hpp"
#include "crutchgait/biomech/human_model.hpp"
#include "crutchgait/biomech/mtg.hpp"
#include "crutchgait/multibody.hpp"
#include "crutchgait/nlp/ocp_solver.hpp"

using namespace crutchgait;
namespace bio = crutchgait::biomech;
namespace mb = crutchgait::multibody;
using ocp::Bounds;
using Seg = bio::DeLevaSegment;

constexpr double kTarget = 1.35;       // final hip flexion [rad]
constexpr double kEffortWeight = 6.0;  // w [1/activation²]: larger = slower, gentler swings
const std::string kCoordinate = "hip_flexion_r";

// ---- 1. The multibody model: a 1-DOF ModelSpec. The thigh hangs from a hinge on the ground (the pelvis is
// fixed); shank and foot are welded on (joints without steps). Frames: y up, x forward, z right; each body
// frame sits at its upper joint. Rotating about +z swings the leg forward: + = hip flexion, as in OpenSim.
mb::BodySpec segmentBody(const bio::Subject& s, Seg seg, const mb::Vec3& com) {
  const auto p = bio::segmentParameters(seg, s.sex, s.height_m, s.mass_kg);
  mb::BodySpec b;
  b.name = p.name, b.mass = p.mass, b.com = com;
  // de Leva's radii of gyration: sagittal = antero-posterior axis, transverse = medio-lateral (z: the one
  // that matters here), longitudinal = along the segment.
  b.inertia = mb::Vec3(p.inertia_sagittal, p.inertia_longitudinal, p.inertia_transverse).asDiagonal();
  return b;
}

mb::Model buildLegPendulum(const bio::Subject& s) {
  auto length = [&](Seg g) { return bio::segmentParameters(g, s.sex, s.height_m, s.mass_kg).length; };
  auto com = [&](Seg g) { return bio::segmentParameters(g, s.sex, s.height_m, s.mass_kg).com_from_origin; };
  const double ankle_height = 0.039 * s.height_m, heel_behind_ankle = (6.0 / 180.0) * s.height_m;
  mb::ModelSpec spec;
  spec.name = "leg_pendulum";
  spec.bodies = {segmentBody(s, Seg::Thigh, {0, -com(Seg::Thigh), 0}),  // de Leva origins: hip, knee, heel
                 segmentBody(s, Seg::ShankToAnkle, {0, -com(Seg::ShankToAnkle), 0}),
                 segmentBody(s, Seg::Foot, {com(Seg::Foot) - heel_behind_ankle, -0.5 * ankle_height, 0})};
  mb::JointSpec hip, knee, ankle;
  hip.name = "hip_r", hip.parent = "ground", hip.child = spec.bodies[0].name;
  mb::JointStepSpec flexion;  // one rotation about z driven by the coordinate, with its range
  flexion.coordinate = kCoordinate, flexion.lower = -0.5, flexion.upper = 2.0;
  hip.steps = {flexion};
  knee.name = "knee_r", knee.parent = spec.bodies[0].name, knee.child = spec.bodies[1].name;  // welds
  knee.location_in_parent = mb::Vec3(0.0, -length(Seg::Thigh), 0.0);
  ankle.name = "ankle_r", ankle.parent = spec.bodies[1].name, ankle.child = spec.bodies[2].name;
  ankle.location_in_parent = mb::Vec3(0.0, -length(Seg::ShankToAnkle), 0.0);
  spec.joints = {hip, knee, ankle};
  return mb::Model(spec);
}

// ---- 2. The optimal control problem. States q, qd (+ activations with activation dynamics); controls
// the activations a (or the neural excitations u). Dynamics in implicit form, as the gait problems use:
// the engine adds the controls der(q), der(qd), ... and we write residuals that must vanish:
//   der(q) − qd = 0,   τ_ID(q, qd, der(qd)) − τ_MTG(a, q, qd) = 0,   der(a) − ȧ(u, a) = 0.
// τ_ID is the multibody inverse dynamics, taped through CppAD like every other function here.
struct Swing {
  nlp::OcpResult result;
  double peak_flex = 0, peak_ext = 0, movement_time = 0, peak_velocity = 0, id_error = 0;
};

Swing solveSwing(const mb::Model& model, const bio::MtgPair& pair, bool activation_dynamics) {
  ocp::Problem problem;
  ocp::Phase& ph = problem.addPhase("swing");
  ph.setFinalTime({0.05, 2.0});  // free final time (t0 = 0)
  // addState(name, path bounds, initial bounds, final bounds): hanging at rest -> target at rest.
  ph.addState("q", {-0.5, 2.0}, Bounds::fixed(0.0), Bounds::fixed(kTarget));
  ph.addState("qd", {-20, 20}, Bounds::fixed(0.0), Bounds::fixed(0.0));
  const std::string control = activation_dynamics ? "u_" : "a_";
  if (activation_dynamics) {  // activations become states that start relaxed
    ph.addState("a_flex", {0, 1}, Bounds::fixed(0.0));
    ph.addState("a_ext", {0, 1}, Bounds::fixed(0.0));
  }
  ph.addControl(control + "flex", {0, 1});
  ph.addControl(control + "ext", {0, 1});
  std::vector<std::string> residuals = {"velocity", "torque"};
  if (activation_dynamics) residuals.insert(residuals.end(), {"act_flex", "act_ext"});
  const bio::ActivationDynamics act;  // 50 ms / 50 ms (RBDL)
  // A generic lambda: the engine instantiates it with CppAD's scalar and records it once on a tape.
  ph.setImplicitDynamics(
      residuals,
      [&model, pair, act, activation_dynamics](const auto& in, const auto& xdot, auto& r) {
        using S = std::decay_t<decltype(in.t)>;
        const S a_flex = activation_dynamics ? in.x[2] : in.u[0];
        const S a_ext = activation_dynamics ? in.x[3] : in.u[1];
        const S tau_mtg = bio::mtgTorque(pair, a_flex, a_ext, in.x[0], in.x[1]).total;
        mb::Data<S> data(model);  // workspace; allocated only while taping
        const mb::VectorX<S> q = in.x.segment(0, 1), qd = in.x.segment(1, 1), qdd = xdot.segment(1, 1);
        r[0] = xdot[0] - in.x[1];
        r[1] = mb::inverseDynamics<S>(model, data, q, qd, qdd)[0] - tau_mtg;
        if (activation_dynamics) {
          r[2] = xdot[2] - bio::activationRate(act, in.u[0], in.x[2]);
          r[3] = xdot[3] - bio::activationRate(act, in.u[1], in.x[3]);
        }
      },
      Bounds{-5000, 5000});
  ph.addIntegral(
      "effort", [](const auto& in) { return in.u[0] * in.u[0] + in.u[1] * in.u[1]; }, kEffortWeight);
  problem.addMayer("time", [](const auto& e) { return e.phase(0).tf; });

  // ---- 3. Mesh, scaling, solve. 10 LGR intervals of degree 3 is coarse but enough for a smooth swing.
  // Scaling: the derivative controls share one wide bound, so give Ipopt their typical sizes instead.
  nlp::OcpSolveOptions options;
  auto& mag = options.transcription.scaling.variable_magnitudes;
  mag = {{"der(q)", 10.0}, {"der(qd)", 50.0}};
  if (activation_dynamics) mag.insert({{"der(a_flex)", 10.0}, {"der(a_ext)", 10.0}});
  options.transcription.scaling.constraint_magnitudes = {{"torque", 10.0}};
  options.solver.ipopt.set("tol", 1e-8);
  Swing out{nlp::solveOcp(problem, {transcription::Mesh::uniform(10, 3)}, {}, options)};

  // ---- 4. Reading the result: named columns of states/controls, node times, objective by term.
  const nlp::PhaseSolution& s = out.result.phases[0];
  const int ca = s.controlColumn(control + "flex"), ce = s.controlColumn(control + "ext");
  const int sa = activation_dynamics ? s.stateColumn("a_flex") : -1;
  out.movement_time = s.tf;
  out.peak_velocity = s.states.col(s.stateColumn("qd")).cwiseAbs().maxCoeff();
  out.peak_flex = activation_dynamics ? s.states.col(sa).maxCoeff() : s.controls.col(ca).maxCoeff();
  out.peak_ext = activation_dynamics ? s.states.col(sa + 1).maxCoeff() : s.controls.col(ce).maxCoeff();
  // Independent check in plain doubles: inverse dynamics of the solution = MTG torque at every node.
  mb::Data<double> data(model);
  for (int j = 0; j < s.controls.rows(); ++j) {
    const Eigen::VectorXd q = s.states.row(j).segment(0, 1), qd = s.states.row(j).segment(1, 1);
    const Eigen::VectorXd qdd = s.controls.row(j).segment(s.controlColumn("der(qd)"), 1);
    const double a_flex = activation_dynamics ? s.states(j, sa) : s.controls(j, ca);
    const double a_ext = activation_dynamics ? s.states(j, sa + 1) : s.controls(j, ce);
    const double tau = bio::mtgTorque(pair, a_flex, a_ext, q[0], qd[0]).total;
    out.id_error =
        std::max(out.id_error, std::abs(mb::inverseDynamics<double>(model, data, q, qd, qdd)[0] - tau));
  }
  return out;
}

// ---- 5. The parameter study: each case edits one MTG parameter of the baseline pair and re-solves.
struct Case {
  std::string parameter, value;
  std::function<void(bio::MtgPair&)> edit;
  bool activation_dynamics = false;
};

void scaleVelocity(bio::MtgGenerator& g, double f) {  // derived curve constants need makeVelocityCurve
  g.velocity = bio::makeVelocityCurve(g.velocity.omega_max * f, g.velocity.tv_half, g.velocity.tv_ecc);
}

int main(int argc, char** argv) {
  bool check = false;
  std::string csv;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--check"))
      check = true;
    else if (!std::strcmp(argv[i], "--csv") && i + 1 < argc)
      csv = argv[++i];
    else
      return std::fprintf(stderr, "usage: %s [--check] [--csv FILE]\n", argv[0]), 2;
  }
  const bio::Subject subject = bio::referenceSubject("male_185cm_80kg");
  const mb::Model model = buildLegPendulum(subject);
  // The library's loader scales the set to the subject; with no limit-torque set the pair uses the
  // generators' own passive curves (plus 0.1 N·m·s/rad damping).
  const bio::MtgSet gymnast = bio::loadMtgSet(CRUTCHGAIT_MODELS_DIR "/mtg/gymnast_whole_body.toml",
                                              {subject.mass_kg, subject.height_m});
  const bio::MtgPair base = bio::assembleMtgPairs({kCoordinate}, {&gymnast}, nullptr).at(0);
  const std::vector<Case> cases = {
      {"baseline", "-", [](bio::MtgPair&) {}},
      {"flexor tau_max", "x0.7", [](bio::MtgPair& p) { p.positive.strength_scale = 0.7; }},
      {"flexor tau_max", "x0.4",
       [](bio::MtgPair& p) {
         std::vector<bio::MtgPair> v{p};  // the weakness API, as a patient file would use it
         bio::applyWeakness(v, {{kCoordinate + ":flexion", 0.4}});
         p = v[0];
       }},
      {"omega_max (both)", "x0.5",
       [](bio::MtgPair& p) { scaleVelocity(p.positive, 0.5), scaleVelocity(p.negative, 0.5); }},
      {"flexor angle width", "sigma x0.5", [](bio::MtgPair& p) { p.positive.active.width *= 0.5; }},
      {"flexor peak angle", "0 rad", [](bio::MtgPair& p) { p.positive.active.peak = 0.0; }},
      {"extensor passive", "stiffness x3", [](bio::MtgPair& p) { p.negative.passive.torque_at_one *= 3.0; }},
      {"activation dyn.", "50/50 ms", [](bio::MtgPair&) {}, true},
  };
  std::printf("%-19s %-13s %-8s %5s %9s %7s %7s %7s %8s %8s\n", "parameter", "value", "status", "iter",
              "objective", "a_flex", "a_ext", "T [s]", "|qd|max", "ID err");
  std::vector<Swing> runs;
  for (const Case& c : cases) {
    bio::MtgPair pair = base;
    c.edit(pair);
    runs.push_back(solveSwing(model, pair, c.activation_dynamics));
    const Swing& r = runs.back();
    std::printf("%-19s %-13s %-8s %5d %9.5f %7.4f %7.4f %7.4f %8.3f %8.1e\n", c.parameter.c_str(),
                c.value.c_str(), r.result.status_text.c_str(), r.result.iterations, r.result.objective,
                r.peak_flex, r.peak_ext, r.movement_time, r.peak_velocity, r.id_error);
  }
  if (!csv.empty()) {  // baseline trajectory at the state nodes (controls: at the collocation points)
    const nlp::PhaseSolution& s = runs[0].result.phases[0];
    std::ofstream f(csv);
    f << "t,q,qd,a_flex,a_ext\n";
    for (int j = 0; j < s.time.size(); ++j) {  // the last state node (t = T) has no control
      f << s.time[j] << ',' << s.states(j, 0) << ',' << s.states(j, 1);
      if (j < s.controls.rows()) f << ',' << s.controls(j, 0) << ',' << s.controls(j, 1);
      f << '\n';
    }
  }
  if (!check) return 0;
  // ---- 6. Checks that cannot be faked: optimality, physics, and trends that follow from the problem.
  int failures = 0;
  auto expect = [&](bool ok, const std::string& what) {
    if (!ok) ++failures, std::printf("CHECK FAILED: %s\n", what.c_str());
  };
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& r = runs[i];
    const std::string name = cases[i].parameter + " " + cases[i].value;
    expect(r.result.status_text == "optimal", name + ": status " + r.result.status_text);
    const auto& s = r.result.phases[0];
    expect(std::abs(s.states(s.time.size() - 1, 0) - kTarget) < 1e-6, name + ": final angle off target");
    expect(r.id_error < 1e-4, name + ": inverse dynamics != MTG torque (N·m)");
  }
  const double J0 = runs[0].result.objective;
  // Weaker flexor, narrower torque-angle curve, activation dynamics: every trajectory costs at least as
  // much as before (more activation per N·m, or fewer reachable activations), so the optimum cannot drop.
  for (int i : {1, 2, 4, 7})
    expect(runs[i].result.objective > J0, cases[i].parameter + ": objective did not rise");
  expect(runs[2].result.objective > runs[1].result.objective, "x0.4 flexor must cost more than x0.7");
  // Weakness: the muscle must work harder (peak activation) and the swing gets slower.
  expect(runs[1].peak_flex > runs[0].peak_flex && runs[2].peak_flex > runs[1].peak_flex,
         "weaker flexor: peak flexor activation must rise");
  expect(runs[2].movement_time > runs[1].movement_time && runs[1].movement_time > runs[0].movement_time,
         "weaker flexor: movement must get slower");
  // A lower omega_max loses torque at speed: the optimal swing is slower.
  expect(runs[3].peak_velocity < runs[0].peak_velocity, "lower omega_max: peak velocity must drop");
  std::printf(failures ? "%d check(s) failed\n" : "all checks passed\n", failures);
  return failures ? 1 : 0;
}
