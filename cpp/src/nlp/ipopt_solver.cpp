#include "crutchgait/nlp/ipopt_solver.hpp"

#include <IpoptConfig.h>
#include <dlfcn.h>

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <stdexcept>

#include "crutchgait/stop_signals.hpp"
#include "crutchgait/user_error.hpp"
#include "single_threaded_blas.hpp"

namespace crutchgait::nlp {
namespace {

using Clock = std::chrono::steady_clock;
using Ipopt::Index;
using Ipopt::Number;

SolveStatus mapStatus(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return SolveStatus::Optimal;
    case Ipopt::Solved_To_Acceptable_Level:
      return SolveStatus::Acceptable;
    case Ipopt::Infeasible_Problem_Detected:
      return SolveStatus::Infeasible;
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return SolveStatus::TinyStep;
    case Ipopt::Diverging_Iterates:
      return SolveStatus::DivergingIterates;
    case Ipopt::User_Requested_Stop:
      return SolveStatus::Interrupted;
    case Ipopt::Feasible_Point_Found:
      return SolveStatus::FeasiblePointFound;
    case Ipopt::Maximum_Iterations_Exceeded:
      return SolveStatus::MaximumIterations;
    case Ipopt::Restoration_Failed:
      return SolveStatus::RestorationFailed;
    case Ipopt::Error_In_Step_Computation:
      return SolveStatus::ErrorInStepComputation;
    case Ipopt::Maximum_CpuTime_Exceeded:
      return SolveStatus::MaximumCpuTime;
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return SolveStatus::TooFewDegreesOfFreedom;
    case Ipopt::Invalid_Problem_Definition:
      return SolveStatus::InvalidProblem;
    case Ipopt::Invalid_Option:
      return SolveStatus::InvalidOption;
    case Ipopt::Invalid_Number_Detected:
      return SolveStatus::InvalidNumber;
    case Ipopt::Insufficient_Memory:
      return SolveStatus::InsufficientMemory;
    default:
      return SolveStatus::Error;  // Unrecoverable_Exception, NonIpopt_Exception_Thrown, Internal_Error
  }
}

void requireEntries(const Eigen::VectorXd& v, int expected, const std::string& what, const std::string& per) {
  if (v.size() != expected)
    throw std::invalid_argument(what + " has " + std::to_string(v.size()) + " entries, expected " +
                                std::to_string(expected) + " (one per " + per + " of the NLP)");
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw std::invalid_argument(what + "[" + std::to_string(i) + "] is " + std::to_string(v[i]) +
                                  ", expected a finite number");
}

void requireNonNegative(const Eigen::VectorXd& v, const std::string& what) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (v[i] < 0.0)
      throw std::invalid_argument(what + "[" + std::to_string(i) + "] is " + std::to_string(v[i]) +
                                  ", expected a bound multiplier >= 0");
}

void checkDualStart(const DualStart& dual, int n, int m) {
  requireEntries(dual.constraint_multipliers, m, "dual start: constraint multipliers", "constraint");
  requireEntries(dual.lower_bound_multipliers, n, "dual start: lower bound multipliers", "variable");
  requireEntries(dual.upper_bound_multipliers, n, "dual start: upper bound multipliers", "variable");
  requireNonNegative(dual.lower_bound_multipliers, "dual start: lower bound multipliers");
  requireNonNegative(dual.upper_bound_multipliers, "dual start: upper bound multipliers");
}

/// The adapter: forwards Ipopt's calls to the SparseNlp, times them, records iterates and history.
class IpoptAdapter final : public Ipopt::TNLP {
 public:
  IpoptAdapter(transcription::SparseNlp& nlp, const SolverOptions& options, NlpSolution& out)
      : nlp_(nlp), options_(options), out_(out) {
    start_ = options.initial_point.size() > 0 ? options.initial_point : nlp.initialPoint();
    requireEntries(start_, nlp.variableCount(), "initial point", "variable");
    if (options.dual_start) checkDualStart(*options.dual_start, nlp.variableCount(), nlp.constraintCount());
    last_iterate_ = start_;
  }
  IpoptAdapter(const IpoptAdapter&) = delete;
  IpoptAdapter& operator=(const IpoptAdapter&) = delete;

  bool finalized() const { return finalized_; }
  const Eigen::VectorXd& lastIterate() const { return last_iterate_; }
  double evaluationSeconds() const { return eval_seconds_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = nlp_.variableCount();
    m = nlp_.constraintCount();
    nnz_jac = static_cast<Index>(nlp_.jacobianRows().size());
    nnz_h = static_cast<Index>(nlp_.hessianRows().size());
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    const auto inf = [](double v) { return std::isfinite(v) ? v : (v > 0 ? 1e300 : -1e300); };
    for (Index i = 0; i < n; ++i) {
      xl[i] = inf(nlp_.variableLower()[i]);
      xu[i] = inf(nlp_.variableUpper()[i]);
    }
    for (Index i = 0; i < m; ++i) {
      gl[i] = inf(nlp_.constraintLower()[i]);
      gu[i] = inf(nlp_.constraintUpper()[i]);
    }
    return true;
  }
  // Ipopt asks for multipliers only under warm_start_init_point = yes, which solveNlp allows only with a
  // dual start. Ipopt scales what it gets here itself (the TNLP interface is in the NLP's own units).
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index m,
                          bool init_lambda, Number* lambda) override {
    const std::optional<DualStart>& dual = options_.dual_start;
    if ((init_z || init_lambda) && !dual) return false;
    if (init_x) std::copy(start_.data(), start_.data() + n, x);
    if (init_z) {
      std::copy(dual->lower_bound_multipliers.data(), dual->lower_bound_multipliers.data() + n, z_L);
      std::copy(dual->upper_bound_multipliers.data(), dual->upper_bound_multipliers.data() + n, z_U);
    }
    if (init_lambda)
      std::copy(dual->constraint_multipliers.data(), dual->constraint_multipliers.data() + m, lambda);
    return true;
  }
  bool get_scaling_parameters(Number& obj_scaling, bool& use_x_scaling, Index n, Number* x_scaling,
                              bool& use_g_scaling, Index m, Number* g_scaling) override {
    obj_scaling = nlp_.objectiveScaling();
    const Eigen::VectorXd xs = nlp_.variableScaling(), gs = nlp_.constraintScaling();
    use_x_scaling = xs.size() == n;
    use_g_scaling = gs.size() == m;
    if (use_x_scaling) std::copy(xs.data(), xs.data() + n, x_scaling);
    if (use_g_scaling) std::copy(gs.data(), gs.data() + m, g_scaling);
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    return timed(out_.timing.objective_evaluations, [&] {
      f = nlp_.objective(x);
      return std::isfinite(f);
    });
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    return timed(out_.timing.gradient_evaluations, [&] {
      nlp_.objectiveGradient(x, grad);
      last_iterate_ = Eigen::Map<const Eigen::VectorXd>(x, n);
      return true;
    });
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    return timed(out_.timing.constraint_evaluations, [&] {
      nlp_.constraints(x, g);
      return true;
    });
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index, Index nele, Index* rows, Index* cols,
                  Number* values) override {
    if (values == nullptr) {
      std::copy(nlp_.jacobianRows().begin(), nlp_.jacobianRows().end(), rows);
      std::copy(nlp_.jacobianCols().begin(), nlp_.jacobianCols().end(), cols);
      (void)nele;
      return true;
    }
    return timed(out_.timing.jacobian_evaluations, [&] {
      nlp_.jacobianValues(x, values);
      last_iterate_ = Eigen::Map<const Eigen::VectorXd>(x, n);
      return true;
    });
  }
  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool, Index,
              Index* rows, Index* cols, Number* values) override {
    if (values == nullptr) {
      std::copy(nlp_.hessianRows().begin(), nlp_.hessianRows().end(), rows);
      std::copy(nlp_.hessianCols().begin(), nlp_.hessianCols().end(), cols);
      return true;
    }
    return timed(out_.timing.hessian_evaluations, [&] {
      nlp_.hessianValues(x, obj_factor, lambda, values);
      return true;
    });
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L, const Number* z_U,
                         Index m, const Number* g, const Number* lambda, Number obj_value,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    finalized_ = true;
    out_.x = Eigen::Map<const Eigen::VectorXd>(x, n);
    out_.lower_bound_multipliers = Eigen::Map<const Eigen::VectorXd>(z_L, n);
    out_.upper_bound_multipliers = Eigen::Map<const Eigen::VectorXd>(z_U, n);
    out_.g = Eigen::Map<const Eigen::VectorXd>(g, m);
    out_.constraint_multipliers = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    out_.objective = obj_value;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj_value, Number inf_pr,
                             Number inf_du, Number mu, Number d_norm, Number regularization_size,
                             Number alpha_du, Number alpha_pr, Index ls_trials, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    IterationRecord r;
    r.iteration = iter;
    r.objective = obj_value;
    r.primal_infeasibility = inf_pr;
    r.dual_infeasibility = inf_du;
    r.barrier_parameter = mu;
    r.step_norm = d_norm;
    r.regularization = regularization_size;
    r.dual_step = alpha_du;
    r.primal_step = alpha_pr;
    r.line_search_trials = ls_trials;
    r.restoration = mode == Ipopt::RestorationPhaseMode;
    out_.history.push_back(r);
    printProgress(r);
    if (options_.on_iteration && !options_.on_iteration(r)) return stop("callback");
    if (options_.stop_on_signals && stopSignal() != 0) return stop(stopSignalName());
    if (!options_.stop_file.empty() && std::filesystem::exists(options_.stop_file))
      return stop("stop file " + options_.stop_file);
    if (options_.deadline && Clock::now() >= *options_.deadline) {
      timed_out_ = true;
      return stop("wall-time limit");
    }
    return true;
  }
  /// The solve stopped because its deadline passed (not because of the user).
  bool timedOut() const { return timed_out_; }

 private:
  template <class F>
  bool timed(int& counter, F&& f) {
    const auto t0 = Clock::now();
    bool ok = false;
    try {
      ok = f();
    } catch (const std::exception& e) {
      if (out_.error.empty()) out_.error = e.what();
      ok = false;
    }
    eval_seconds_ += std::chrono::duration<double>(Clock::now() - t0).count();
    ++counter;
    return ok;
  }
  bool stop(const std::string& why) {
    out_.stop_reason = why;
    return false;
  }
  void printProgress(const IterationRecord& r) {
    if (!options_.progress || options_.progress_every <= 0 || r.iteration % options_.progress_every != 0)
      return;
    std::ostream& os = *options_.progress;
    if (!header_printed_) {
      os << "columns: infeasibility = largest constraint violation (scaled), optimality = dual infeasibility "
            "(how far from a stationary point); both fall below the tolerance at convergence; lg(mu) barrier "
            "parameter, ||d|| step, lg(rg) regularization, alpha_du/alpha_pr step sizes, ls line-search "
            "trials, r = restoration\n";
      os << "iter    objective  infeasibility  optimality  lg(mu)    ||d||  lg(rg)  alpha_du  alpha_pr  ls  "
            "elapsed\n";
      header_printed_ = true;
    }
    char line[180];
    std::snprintf(
        line, sizeof line, "%4d%c %13.6e %14.2e %11.2e %6.1f %9.2e %6s %9.2e %9.2e %3d %7.1fs\n", r.iteration,
        r.restoration ? 'r' : ' ', r.objective, r.primal_infeasibility, r.dual_infeasibility,
        std::log10(std::max(r.barrier_parameter, 1e-300)), r.step_norm,
        r.regularization > 0 ? std::to_string(std::log10(r.regularization)).substr(0, 5).c_str() : "-",
        r.dual_step, r.primal_step, r.line_search_trials,
        std::chrono::duration<double>(Clock::now() - started_).count());
    os << line << std::flush;
  }

  transcription::SparseNlp& nlp_;
  const SolverOptions& options_;
  NlpSolution& out_;
  Eigen::VectorXd start_, last_iterate_;
  bool finalized_ = false, header_printed_ = false, timed_out_ = false;
  Clock::time_point started_ = Clock::now();  ///< the elapsed time of the progress lines counts from here
  double eval_seconds_ = 0.0;
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// Empty when the shared library loads, else dlerror's message.
std::string loadError(const char* name) {
  void* handle = dlopen(name, RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* message = dlerror();
    return message ? message : "dlopen failed";
  }
  dlclose(handle);
  return {};
}

}  // namespace

std::string ipoptVersion() {
  return IPOPT_VERSION;
}

std::string statusName(SolveStatus status) {
  switch (status) {
    case SolveStatus::Optimal:
      return "optimal";
    case SolveStatus::Acceptable:
      return "acceptable";
    case SolveStatus::Infeasible:
      return "infeasible";
    case SolveStatus::MaximumIterations:
      return "maximum iterations";
    case SolveStatus::MaximumCpuTime:
      return "maximum cpu time";
    case SolveStatus::MaximumWallTime:
      return "wall-time limit reached";
    case SolveStatus::RestorationFailed:
      return "restoration failed";
    case SolveStatus::Interrupted:
      return "interrupted";
    case SolveStatus::TinyStep:
      return "search direction too small";
    case SolveStatus::DivergingIterates:
      return "diverging iterates";
    case SolveStatus::FeasiblePointFound:
      return "feasible point found";
    case SolveStatus::ErrorInStepComputation:
      return "error in step computation";
    case SolveStatus::InvalidNumber:
      return "invalid number detected";
    case SolveStatus::TooFewDegreesOfFreedom:
      return "too few degrees of freedom";
    case SolveStatus::InvalidProblem:
      return "invalid problem definition";
    case SolveStatus::InvalidOption:
      return "invalid option";
    case SolveStatus::InsufficientMemory:
      return "insufficient memory";
    case SolveStatus::Error:
      return "error";
  }
  return "error";
}

namespace {

/// An option Ipopt refused: the key is the option's name.
UserError rejectedOption(const std::string& name, const std::string& value) {
  return UserError("", name, value, "an Ipopt option of that name with a value of its type and range");
}

void setOptions(Ipopt::OptionsList& list, const IpoptOptions& options) {
  for (const auto& [name, value] : options.strings())
    if (!list.SetStringValue(name, value)) throw rejectedOption(name, "'" + value + "'");
  for (const auto& [name, value] : options.integers())
    if (!list.SetIntegerValue(name, value)) throw rejectedOption(name, std::to_string(value));
  for (const auto& [name, value] : options.numbers())
    if (!list.SetNumericValue(name, value)) throw rejectedOption(name, std::to_string(value));
}

}  // namespace

// Measured with Ipopt 3.11.9 by restarting solves from their own final iterate (iterations of the restart):
// - the pushes off the bounds (warm_start_bound_push/_frac, _slack_bound_push/_frac, _mult_bound_push, all
//   set alike): the default 2D gait case 0 / 2 / 5 iterations at 1e-9 / 1e-6 / 1e-3 (Ipopt's default); the
//   brachistochrone, Bryson-Denham and LQR test problems (10 intervals of degree 4, mu_init 1e-9) 0-2 at
//   1e-9 and 1-4 at 1e-3. The 5 % faster gait case from the default case's iterate: 18-25 at any push.
// - mu_init: no effect under mu_strategy adaptive (the gait layer's; the adaptive strategy takes the barrier
//   parameter from the start's complementarity: identical iterations for mu_init 1e-9 ... 0.1); under
//   monotone (Ipopt's default) the brachistochrone restart took 2 / 7 / 13 / 17 / 11 iterations at mu_init
//   1e-9 / 1e-7 / 1e-5 / 1e-3 / 0.1.
IpoptOptions warmStartOptions() {
  IpoptOptions o;
  o.set("warm_start_init_point", "yes");
  o.set("warm_start_bound_push", 1e-9);
  o.set("warm_start_bound_frac", 1e-9);
  o.set("warm_start_slack_bound_push", 1e-9);
  o.set("warm_start_slack_bound_frac", 1e-9);
  o.set("warm_start_mult_bound_push", 1e-9);
  o.set("mu_init", 1e-9);
  return o;
}

IpoptOptions accurateToleranceOptions() {
  IpoptOptions o;
  o.set("tol", 1e-12);
  o.set("constr_viol_tol", 1e-12);
  o.set("dual_inf_tol", 1e-10);
  o.set("compl_inf_tol", 1e-12);
  o.set("acceptable_iter", 0);  // never stop at a merely acceptable point
  // Ipopt relaxes every bound by 1e-8 (relative) by default, which moves an optimum on an active bound by
  // as much: a bang-bang control at |u| = 1 + 1e-8 ends a minimum-time problem 1e-8 early.
  o.set("bound_relax_factor", 0.0);
  return o;
}

void checkLinearSolverAvailable(const std::string& linear_solver) {
  const std::string name = lower(linear_solver);
  if (name == "mumps") return;
  if (name == "ma27" || name == "ma57" || name == "ma77" || name == "ma86" || name == "ma97") {
    const std::string error = loadError("libhsl.so");
    if (!error.empty())
      throw UserError("", "linear_solver", "'" + linear_solver + "'",
                      "'mumps', or HSL installed as libhsl.so on the library path (this Ipopt loads the "
                      "HSL solvers at run time, and libhsl.so could not be loaded: " +
                          error + ")");
    return;
  }
  if (name == "pardiso") {
    const std::string error = loadError("libpardiso.so");
    if (!error.empty())
      throw UserError("", "linear_solver", "'pardiso'",
                      "'mumps' (libpardiso.so could not be loaded: " + error + ")");
    return;
  }
  throw UserError("", "linear_solver", "'" + linear_solver + "'",
                  "mumps, or ma27/ma57/ma77/ma86/ma97 with libhsl.so, or pardiso with libpardiso.so (the "
                  "solvers this Ipopt build can use)");
}

namespace {

/// An Ipopt application with `options` over our defaults (quiet; user scaling when `scaled`; the warm-start
/// options for a dual start), initialized: a rejected option or an unavailable linear solver is a UserError.
Ipopt::SmartPtr<Ipopt::IpoptApplication> configuredApplication(const IpoptOptions& options, bool scaled,
                                                               bool dual_start) {
  const auto& strings = options.strings();
  const auto linear = strings.find("linear_solver");
  if (linear != strings.end()) checkLinearSolverAvailable(linear->second);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::SmartPtr<Ipopt::OptionsList> list = app->Options();
  // Defaults that pass-through options may override: quiet Ipopt (our progress lines instead), our scaling.
  list->SetIntegerValue("print_level", 0);
  list->SetStringValue("sb", "yes");
  if (scaled) list->SetStringValue("nlp_scaling_method", "user-scaling");
  if (dual_start) setOptions(*list, warmStartOptions());
  setOptions(*list, options);
  if (app->Initialize() != Ipopt::Solve_Succeeded)
    throw UserError::problem("", "ipopt options",
                             "Ipopt failed to initialize (invalid options or options file)");
  return app;
}

}  // namespace

void checkIpoptOptions(const IpoptOptions& options) {
  configuredApplication(options, false, false);
}

NlpSolution solveNlp(transcription::SparseNlp& nlp, const SolverOptions& options) {
  useSingleThreadedBlas();
  const bool scaled =
      nlp.variableScaling().size() > 0 || nlp.constraintScaling().size() > 0 || nlp.objectiveScaling() != 1.0;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app =
      configuredApplication(options.ipopt, scaled, options.dual_start.has_value());
  Ipopt::SmartPtr<Ipopt::OptionsList> list = app->Options();
  std::string warm_start;
  list->GetStringValue("warm_start_init_point", warm_start, "");
  if (lower(warm_start) == "yes" && !options.dual_start)
    throw UserError("", "warm_start_init_point", "'yes'",
                    "'no' here: this solve has no multipliers to start from (a warm start from a solution "
                    "gives them)");

  NlpSolution out;
  list->GetStringValue("linear_solver", out.linear_solver, "");
  list->GetStringValue("hessian_approximation", out.hessian_approximation, "");
  Ipopt::SmartPtr<IpoptAdapter> adapter = new IpoptAdapter(nlp, options, out);
  const auto t0 = Clock::now();
  Ipopt::ApplicationReturnStatus status;
  {
    std::optional<StopOnSignals> stop_on_signals;
    if (options.stop_on_signals) stop_on_signals.emplace();
    status = app->OptimizeTNLP(Ipopt::GetRawPtr(adapter));
  }
  out.timing.total = std::chrono::duration<double>(Clock::now() - t0).count();
  out.timing.nlp_evaluation = adapter->evaluationSeconds();
  out.timing.solver = out.timing.total - out.timing.nlp_evaluation;
  out.status = adapter->timedOut() ? SolveStatus::MaximumWallTime : mapStatus(status);
  if (out.status == SolveStatus::Interrupted && out.stop_reason.empty()) out.stop_reason = "user stop";
  out.status_text = statusName(out.status);
  out.success = isSuccess(out.status);
  out.iterations = out.history.empty() ? 0 : out.history.back().iteration;
  if (!adapter->finalized()) {
    // Ipopt did not report a final point (e.g. an error before the first iteration): use our record.
    out.x = adapter->lastIterate();
    const int m = nlp.constraintCount();
    out.g.resize(m);
    try {
      nlp.constraints(out.x.data(), out.g.data());
      out.objective = nlp.objective(out.x.data());
    } catch (const std::exception& e) {
      if (out.error.empty()) out.error = e.what();
    }
    out.constraint_multipliers = Eigen::VectorXd::Zero(m);
    out.lower_bound_multipliers = out.upper_bound_multipliers = Eigen::VectorXd::Zero(out.x.size());
  }
  return out;
}

}  // namespace crutchgait::nlp
