#include "crutchgait/gait/solve.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cppad/configure.hpp>

#include "crutchgait/gait/physics_checks.hpp"
#include "crutchgait/multibody.hpp"

namespace crutchgait::gait {

nlp::IpoptOptions ipoptOptionsFor(const GaitConfig& config) {
  nlp::IpoptOptions o;
  o.set("tol", config.solver.tolerance);
  o.set("max_iter", config.solver.max_iterations);
  o.set("linear_solver", config.solver.linear_solver);
  o.set("hessian_approximation", config.solver.hessian);
  o.set("print_level", config.solver.print_level);
  o.set("mu_strategy", "adaptive");
  // The adaptive strategy raised the barrier parameter to 1e4 in the first iterations of the 2.5D jerk case
  // and then needed 40 iterations of Hessian regularization up to 1e10 (645 s); capped at 1: 75 s.
  o.set("mu_max", 1.0);
  if (config.solver.linear_solver == "mumps") {
    // The NLP is already scaled (Ipopt user-scaling from the bounds), and MUMPS's own scaling of the KKT
    // matrix cost iterations: over the 11-case matrix (benchmarks/bench_gait.py) 36-102 iterations and
    // 252 s without it, 54-126 iterations and 282 s with it. Without that scaling MUMPS's automatic
    // ordering picks METIS, whose runs were not repeatable (the same case took 66 or 148 iterations), so the
    // ordering is pinned to the approximate minimum fill (AMF) that the automatic choice used before.
    o.set("mumps_scaling", 0);
    o.set("mumps_pivot_order", 2);
  }
  for (const auto& [name, value] : config.solver.ipopt)
    std::visit([&o, &name](const auto& v) { o.set(name, v); }, value);
  return o;
}

std::map<std::string, std::string> versions() {
  return {{"crutchgait", CRUTCHGAIT_VERSION},
          {"ipopt", nlp::ipoptVersion()},
          {"cppad", CPPAD_PACKAGE_STRING},
          {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                        std::to_string(EIGEN_MINOR_VERSION)},
          {"compiler", __VERSION__}};
}

namespace {

/// Values of one phase solution at the state nodes: states directly, controls from their interval
/// polynomials (the final node extrapolates the last interval).
Eigen::MatrixXd controlsAtStateNodes(const nlp::PhaseSolution& p) {
  // Node k < M is collocation point k (its own control values: at an interval start, the previous
  // interval's polynomial would give an extrapolated value instead); the final node extrapolates.
  Eigen::MatrixXd u(p.time.size(), p.control_names.size());
  const Eigen::Index m = p.controls.rows();
  u.topRows(m) = p.controls;
  u.row(p.time.size() - 1) = p.controlAt(p.time[p.time.size() - 1]).transpose();
  return u;
}

/// States and controls of every result sample. The final state node is no collocation point, so the
/// dynamics do not hold there for the extrapolated controls: with full periodicity it is written as the
/// first sample shifted by the stride (the periodicity constraints make them the same state).
std::pair<Eigen::MatrixXd, Eigen::MatrixXd> resultSamples(const GaitProblem& g, const nlp::PhaseSolution& p) {
  Eigen::MatrixXd x = p.states, u = controlsAtStateNodes(p);
  if (g.config.gait.periodicity == Periodicity::Full) {
    const Eigen::Index last = x.rows() - 1;
    x.row(last) = x.row(0);
    x(last, g.layout.q + g.model->coordinateIndex("pelvis_tx")) += g.config.gait.stride;
    u.row(last) = u.row(0);
  }
  return {x, u};
}

TimeSeries series(std::vector<std::string> names, int samples) {
  TimeSeries t;
  t.names = std::move(names);
  t.values = Eigen::MatrixXd::Zero(samples, static_cast<int>(t.names.size()));
  return t;
}

}  // namespace

GaitResult gaitResultFrom(const GaitProblem& g, const nlp::OcpResult& ocp) {
  const multibody::Model& m = *g.model;
  const VariableLayout& l = g.layout;
  GaitResult r;
  r.config = g.config;
  r.model = m.spec();
  r.ocp = ocp;
  r.body_weight_n = g.body_weight;
  r.system_weight_n = g.system_weight;
  r.versions = versions();
  if (ocp.phases.empty()) return r;
  const nlp::PhaseSolution& p = ocp.phases[0];
  const int n = static_cast<int>(p.time.size());
  const auto [states, u] = resultSamples(g, p);
  r.time = p.time;

  std::vector<std::string> coords, actuated, root;
  for (const auto& c : m.coordinates()) coords.push_back(c.name);
  for (int i : g.actuated) actuated.push_back(coords[i]);
  for (int i : g.root) root.push_back(coords[i]);
  r.coordinates = series(coords, n);
  r.speeds = series(coords, n);
  r.accelerations = series(coords, n);
  r.joint_torques_id = series(actuated, n);
  r.joint_torques_actuator = series(actuated, n);
  r.joint_torques_passive = series(actuated, n);
  r.residuals = series(root, n);
  std::visit([&](const auto& a) { a.prepareResult(r, n); }, g.actuation);
  const auto zeros = [n] { return Eigen::MatrixXd::Zero(n, 3); };
  for (const Contact& c : g.contacts.contacts) {
    r.contacts.push_back({c.name, c.kind, c.side, c.role, zeros(), zeros(), zeros(), {}});
    for (int body : contactBodies(c))
      r.contacts.back().body_loads.push_back({m.bodies()[body].name, zeros(), zeros(), zeros()});
  }

  multibody::Data<double> data(m);
  ContactState<double> contact;
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd x = states.row(k).transpose();
    const Eigen::VectorXd uk = u.row(k).transpose();
    const Eigen::VectorXd q = x.segment(l.q, l.nq), qd = x.segment(l.qd, l.nq);
    const Eigen::VectorXd qdd =
        std::visit([&](const auto& a) { return Eigen::VectorXd(a.accelerations(x, uk)); }, g.actuation);
    multibody::forwardKinematics<double>(m, data, q, qd, Eigen::VectorXd::Zero(l.nq));
    evaluateContacts(m, data, g.contacts, contact);
    const Eigen::VectorXd tau = multibody::inverseDynamics<double>(m, data, q, qd, qdd, contact.external);
    r.coordinates.values.row(k) = q.transpose();
    r.speeds.values.row(k) = qd.transpose();
    r.accelerations.values.row(k) = qdd.transpose();
    std::visit(
        [&](const auto& a) {
          for (size_t j = 0; j < g.actuated.size(); ++j) {
            r.joint_torques_id.values(k, j) = tau[g.actuated[j]];
            const int i = static_cast<int>(j);
            const double joint = a.torque(x, uk, q, qd, i);
            r.joint_torques_actuator.values(k, j) = joint;
            r.joint_torques_passive.values(k, j) = joint - a.activeTorque(x, uk, q, qd, i);
          }
          a.recordSample(k, x, uk, q, qd, r);
        },
        g.actuation);
    for (size_t j = 0; j < g.root.size(); ++j) r.residuals.values(k, j) = tau[g.root[j]];
    for (size_t c = 0; c < g.contacts.contacts.size(); ++c) {
      const ContactWrench w = contactWrench(g.contacts, static_cast<int>(c), contact);
      r.contacts[c].force.row(k) = w.force.transpose();
      r.contacts[c].point.row(k) = w.point.transpose();
      r.contacts[c].torque.row(k) = w.torque.transpose();
      for (BodyLoad& load : r.contacts[c].body_loads) {
        const ContactWrench part =
            contactWrenchOnBody(g.contacts, static_cast<int>(c), m.bodyIndex(load.body), contact);
        load.force.row(k) = part.force.transpose();
        load.point.row(k) = part.point.transpose();
        load.torque.row(k) = part.torque.transpose();
      }
    }
  }
  const int tx = m.coordinateIndex("pelvis_tx");
  r.distance_m = r.coordinates.values(n - 1, tx) - r.coordinates.values(0, tx);
  for (const ocp::VariableSpec& s : g.ocp.phase(0).states())
    if (std::find(coords.begin(), coords.end(), s.name) != coords.end()) r.coordinate_bounds[s.name] = s.path;
  assessPhysics(r);
  return r;
}

GaitResult solveGait(const GaitConfig& config, const GaitSolveOptions& options) {
  const std::unique_ptr<GaitProblem> problem = buildGaitProblem(config, options.base_dir);
  nlp::OcpSolveOptions solve;
  solve.transcription.scaling = problem->scaling;
  solve.solver.ipopt = ipoptOptionsFor(config);
  solve.solver.progress = options.progress;
  solve.solver.progress_every = options.progress_every;
  solve.solver.stop_file = options.stop_file;
  solve.solver.on_iteration = options.on_iteration;
  solve.warm_start = problem->warm_start;
  const nlp::OcpResult ocp = nlp::solveOcp(problem->ocp, {problem->mesh}, problem->guess, solve);
  return gaitResultFrom(*problem, ocp);
}

}  // namespace crutchgait::gait
