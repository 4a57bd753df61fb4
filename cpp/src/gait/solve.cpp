#include "crutchgait/gait/solve.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cppad/configure.hpp>
#include <limits>
#include <memory>
#include <sstream>

#include "crutchgait/gait/continuation.hpp"
#include "crutchgait/gait/guess.hpp"
#include "crutchgait/gait/joint_loads.hpp"
#include "crutchgait/gait/physical_dynamics.hpp"
#include "crutchgait/gait/physics_checks.hpp"
#include "crutchgait/multibody.hpp"
#include "crutchgait/progress_phase.hpp"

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
  r.body_height_m = subjectHeight(g.config.model);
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
  r.joint_loads = jointLoadSeries(m, n);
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
    recordJointLoads(m, data, contact.external, r.joint_loads, k);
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

namespace {

/// One solve of a run: its result and its record (its problem, tapes and all, ends with the solve).
struct StageRun {
  GaitResult result;
  SolveStage stage;
  bool stalled = false;  ///< stopped by the stall rule, not by the user
};

/// Stopped by the user (the callback or the stop file; not the stall rule) or by the run's wall-time
/// limit: either ends the run, whichever stage it reached.
bool stoppedTheRun(const StageRun& s) {
  const nlp::SolveStatus status = s.result.ocp.status;
  return (status == nlp::SolveStatus::Interrupted && !s.stalled) ||
         status == nlp::SolveStatus::MaximumWallTime;
}

/// The user's callback, and the stall rule when `watch` is set (`stalled` tells which of them stopped).
std::function<bool(const nlp::IterationRecord&)> stallWatch(const GaitSolveOptions& options, bool watch,
                                                            bool& stalled) {
  auto least = std::make_shared<double>(std::numeric_limits<double>::infinity());
  return [&options, watch, &stalled, least](const nlp::IterationRecord& r) {
    if (options.on_iteration && !options.on_iteration(r)) return false;
    *least = std::min(*least, r.primal_infeasibility);
    stalled = watch && kStallRule.stalled(r.iteration, *least);
    return !stalled;
  };
}

std::string stallText() {
  std::ostringstream s;
  s << "stalled (constraint violation above " << kStallRule.violation << " for the first "
    << kStallRule.iterations << " iterations)";
  return s.str();
}

/// Refinement options and the compared states (q and q') of a gait problem.
nlp::MeshRefinementOptions refinementOptionsOf(const GaitConfig& config) {
  nlp::MeshRefinementOptions o;
  o.tolerance = config.mesh.tolerance;
  o.max_passes = config.mesh.max_passes;
  o.max_intervals = config.mesh.max_intervals;
  return o;
}

/// A stage's mesh error estimate and, with refinement, its passes.
struct MeshEstimate {
  std::vector<nlp::IntervalError> errors;
  std::vector<nlp::MeshPass> passes;
  std::string stop_reason, warning;
};

/// The mesh error of a converged stage (refining the mesh first when `refine`); a warning says why there
/// is none. Refinement replaces `ocp` by its last converged pass.
MeshEstimate estimateMeshError(const GaitProblem& problem, bool refine, const nlp::OcpSolveOptions& solve,
                               nlp::OcpResult& ocp) {
  MeshEstimate out;
  if (!ocp.success || ocp.phases.empty()) return out;  // an unconverged iterate may not even integrate
  try {
    if (!refine) {
      out.errors = meshErrors(problem, ocp);
      return out;
    }
    // The model's dynamics do not depend on the mesh: one tape serves every pass.
    const nlp::PhaseSolution& first = ocp.phases[0];
    const nlp::StateDerivative dynamics =
        physicalDynamics(problem, first.states.row(0).transpose(), first.controls.row(0).transpose());
    const auto dynamics_for = [&dynamics](const nlp::OcpResult&) { return dynamics; };
    nlp::RefinedSolution refined =
        nlp::refineSolution(problem.ocp, std::move(ocp), dynamics_for, solve,
                            refinementOptionsOf(problem.config), meshErrorOptions(problem));
    ocp = std::move(refined.result);
    out.errors = std::move(refined.errors);
    out.passes = std::move(refined.passes);
    out.stop_reason = refined.stop_reason;
  } catch (const std::exception& e) {
    out.warning = std::string("no mesh error estimate: ") + e.what();
  }
  return out;
}

/// Solves `config` once, within `stage.iteration_limit` iterations and before `deadline`; from
/// `warm_start` when given (a continuation stage), else from the configuration's own guess. `final`
/// stages (those whose result the run may return) get their mesh error estimated.
StageRun runStage(const GaitConfig& config, SolveStage stage,
                  const std::optional<nlp::NlpIterate>& warm_start, const GaitSolveOptions& options,
                  const std::optional<std::chrono::steady_clock::time_point>& deadline, bool final,
                  bool watch_stall = false) {
  StageRun run;
  announcePhase(options.progress, RunPhase::Building);
  const std::unique_ptr<GaitProblem> problem = buildGaitProblem(config, options.base_dir);
  nlp::OcpSolveOptions solve;
  solve.transcription.scaling = problem->scaling;
  solve.solver.ipopt = ipoptOptionsFor(config);
  solve.solver.ipopt.set("max_iter", stage.iteration_limit);
  solve.solver.progress = options.progress;
  solve.solver.progress_every = options.progress_every;
  solve.solver.stop_file = options.stop_file;
  solve.solver.deadline = deadline;
  solve.solver.on_iteration = stallWatch(options, watch_stall, run.stalled);
  solve.warm_start = warm_start ? warm_start : problem->warm_start;
  nlp::OcpResult ocp = nlp::solveOcp(problem->ocp, {problem->mesh}, problem->guess, solve);
  run.result = gaitResultFrom(*problem, ocp);
  if (final) {
    solve.solver.on_iteration = options.on_iteration;                // no stall rule in refinement passes
    const bool refine = config.mesh.refine && run.result.success();  // refine physical optima only
    MeshEstimate estimate = estimateMeshError(*problem, refine, solve, ocp);
    if (estimate.passes.size() > 1) run.result = gaitResultFrom(*problem, ocp);  // the last pass's
    run.result.mesh_errors = std::move(estimate.errors);
    run.result.mesh_passes = std::move(estimate.passes);
    run.result.mesh_refinement = std::move(estimate.stop_reason);
    if (!estimate.warning.empty()) run.result.warnings.push_back(estimate.warning);
  }
  if (run.stalled) run.result.ocp.status_text = stallText();
  stage.iterations = ocp.iterations;
  stage.seconds = ocp.nlp.timing.total;
  if (!run.result.mesh_passes.empty()) {  // every refinement pass counts
    stage.iterations = stage.seconds = 0;
    for (const nlp::MeshPass& p : run.result.mesh_passes)
      stage.iterations += p.iterations, stage.seconds += p.seconds;
  }
  stage.status = run.result.status();
  stage.success = run.result.success();
  stage.warm_start = warm_start ? ocp.warm_start : "";
  run.stage = std::move(stage);
  return run;
}

void announce(const GaitSolveOptions& options, const SolveStage& s, const std::string& why) {
  if (!options.progress) return;
  *options.progress << "\n"
                    << why << "\ncontinuation " << s.name << ": speed " << s.speed << " m/s, stride "
                    << s.stride << " m, injured foot " << s.injured_foot_min << "-" << s.injured_foot_max
                    << " BW, at most " << s.iteration_limit << " iterations\n";
}

std::string stageName(size_t k, size_t stages) {
  return k == 0 ? "neighbour" : "step " + std::to_string(k) + " of " + std::to_string(stages - 1);
}

}  // namespace

GaitResult solveGait(const GaitConfig& config, const GaitSolveOptions& options) {
  std::optional<std::chrono::steady_clock::time_point> deadline;
  if (config.solver.max_wall_time > 0)
    deadline =
        std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                               std::chrono::duration<double>(config.solver.max_wall_time));
  const int budget = config.solver.max_iterations;
  const bool automatic = config.solver.continuation == ContinuationMode::Auto;
  const std::vector<GaitConfig> path = automatic ? continuationPath(config) : std::vector<GaitConfig>{};
  // Without an easier neighbour there is nothing to turn to: the direct solve gets the whole budget.
  const int direct_limit = path.empty() ? budget : std::min(budget, config.solver.direct_iterations);
  StageRun direct = runStage(config, stageOf(config, "direct", direct_limit), std::nullopt, options, deadline,
                             true, !path.empty());
  std::vector<SolveStage> stages{direct.stage};
  if (path.empty() || direct.result.success() || stoppedTheRun(direct)) {
    direct.result.stages = stages;
    return direct.result;
  }
  // The direct solve stalled or ended unphysical: from the easier neighbour toward the target.
  int used = direct.stage.iterations;
  std::optional<nlp::NlpIterate> previous;
  std::optional<StageRun> last;
  std::string why = "direct solve: " + direct.stage.status + "; turning to continuation";
  for (size_t k = 0; k < path.size() && used < budget; ++k) {
    const bool target = k + 1 == path.size();
    GaitConfig stage_config = path[k];
    if (!target)
      stage_config.solver.tolerance = std::max(stage_config.solver.tolerance, kIntermediateTolerance);
    SolveStage stage = stageOf(stage_config, stageName(k, path.size()), budget - used);
    announce(options, stage, why);
    why.clear();
    if (previous) stretchStride(*previous, path[k].gait.stride);
    StageRun run = runStage(stage_config, std::move(stage), previous, options, deadline, target);
    used += run.stage.iterations;
    stages.push_back(run.stage);
    const bool stop = stoppedTheRun(run) || !run.result.ocp.success;  // a stage that did not converge ends it
    previous = run.result.ocp.iterate;
    last = std::move(run);
    if (stop) break;
  }
  const bool reached = last && stages.size() == path.size() + 1 && last->result.success();
  GaitResult result = reached ? std::move(last->result) : std::move(direct.result);
  if (!reached) {
    if (last && stoppedTheRun(*last)) {  // the user's stop or the time limit ends the run, at any stage
      result.ocp.status = last->result.ocp.status;
      result.ocp.status_text = last->result.ocp.status_text;
      result.ocp.success = false;
    }
    result.warnings.push_back("continuation did not reach a success: " + stages.back().name + " " +
                              stages.back().status + "; the result is the direct solve's");
  }
  result.stages = std::move(stages);
  return result;
}

}  // namespace crutchgait::gait
