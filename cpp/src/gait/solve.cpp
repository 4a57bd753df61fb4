#include "crutchgait/gait/solve.hpp"

#include <Eigen/Core>
#include <cppad/configure.hpp>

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
  const Eigen::MatrixXd u = controlsAtStateNodes(p);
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
  r.residuals = series(root, n);
  const bool mtg = l.activation_positive >= 0;
  if (mtg) {
    // Activations by generator name ("knee_angle_r:extension"), as the plots expect.
    std::vector<std::string> act, parts;
    for (const biomech::MtgPair& pair : g.mtg)
      act.push_back(pair.positive.name), act.push_back(pair.negative.name);
    for (const auto& a : actuated)
      for (const char* part : {":active_positive", ":active_negative", ":passive"}) parts.push_back(a + part);
    r.activations = series(act, n);
    r.mtg_components = series(parts, n);
  }
  for (const Contact& c : g.contacts.contacts)
    r.contacts.push_back({c.name, c.kind, c.side, c.role, Eigen::MatrixXd::Zero(n, 3),
                          Eigen::MatrixXd::Zero(n, 3), Eigen::MatrixXd::Zero(n, 3)});

  multibody::Data<double> data(m);
  ContactState<double> contact;
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd x = p.states.row(k).transpose();
    const Eigen::VectorXd uk = u.row(k).transpose();
    const Eigen::VectorXd q = x.segment(l.q, l.nq), qd = x.segment(l.qd, l.nq);
    const Eigen::VectorXd qdd = l.qdd_state >= 0 ? Eigen::VectorXd(x.segment(l.qdd_state, l.nq))
                                                 : Eigen::VectorXd(uk.segment(l.qdd_control, l.nq));
    multibody::forwardKinematics<double>(m, data, q, qd, Eigen::VectorXd::Zero(l.nq));
    evaluateContacts(m, data, g.contacts, contact);
    const Eigen::VectorXd tau = multibody::inverseDynamics<double>(m, data, q, qd, qdd, contact.external);
    r.coordinates.values.row(k) = q.transpose();
    r.speeds.values.row(k) = qd.transpose();
    r.accelerations.values.row(k) = qdd.transpose();
    for (size_t a = 0; a < g.actuated.size(); ++a) {
      const int i = g.actuated[a];
      r.joint_torques_id.values(k, a) = tau[i];
      double actuator = 0.0;
      if (l.tau_state >= 0)
        actuator = x[l.tau_state + a];
      else if (l.tau_control >= 0)
        actuator = uk[l.tau_control + a];
      else {
        const double ap = uk[l.activation_positive + a], an = uk[l.activation_negative + a];
        const auto t = biomech::mtgTorque<double>(g.mtg[a], ap, an, q[i], qd[i]);
        actuator = t.total;
        r.activations.values(k, 2 * a) = ap;
        r.activations.values(k, 2 * a + 1) = an;
        r.mtg_components.values(k, 3 * a) = t.active_positive;
        r.mtg_components.values(k, 3 * a + 1) = t.active_negative;
        r.mtg_components.values(k, 3 * a + 2) = t.passive;
      }
      r.joint_torques_actuator.values(k, a) = actuator;
    }
    for (size_t j = 0; j < g.root.size(); ++j) r.residuals.values(k, j) = tau[g.root[j]];
    int sphere = 0;
    for (size_t c = 0; c < g.contacts.contacts.size(); ++c) {
      const Contact& spec = g.contacts.contacts[c];
      ContactTrajectory& out = r.contacts[c];
      Eigen::Vector3d force = Eigen::Vector3d::Zero(), weighted = Eigen::Vector3d::Zero(),
                      mean = Eigen::Vector3d::Zero();
      double fy = 0.0;
      const int first = sphere;
      for (size_t s = 0; s < spec.spheres.size(); ++s, ++sphere) {
        const auto& f = contact.external[sphere].force;
        force += f;
        const double w = std::max(f.y(), 0.0);
        weighted += w * contact.application[sphere];
        mean += contact.application[sphere];
        fy += w;
      }
      // Centre of pressure: vertical-force-weighted contact points (the mean point when unloaded).
      const Eigen::Vector3d point =
          fy > 1e-6 ? Eigen::Vector3d(weighted / fy) : Eigen::Vector3d(mean / spec.spheres.size());
      Eigen::Vector3d torque = Eigen::Vector3d::Zero();
      for (int s = first; s < sphere; ++s)
        torque += (contact.application[s] - point).cross(contact.external[s].force);
      out.force.row(k) = force.transpose();
      out.point.row(k) = point.transpose();
      out.torque.row(k) = torque.transpose();
    }
  }
  const int tx = m.coordinateIndex("pelvis_tx");
  r.distance_m = r.coordinates.values(n - 1, tx) - r.coordinates.values(0, tx);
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
  const nlp::OcpResult ocp = nlp::solveOcp(problem->ocp, {problem->mesh}, problem->guess, solve);
  return gaitResultFrom(*problem, ocp);
}

}  // namespace crutchgait::gait
