// Solving a SparseNlp with Ipopt. The Ipopt TNLP adapter is private to ipopt_solver.cpp; this header has no
// Ipopt dependency. Every solve returns an NlpSolution whatever happened (status in words, final iterate,
// iteration history, timing); only invalid options or an unavailable linear solver throw.
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "crutchgait/transcription/sparse_nlp.hpp"

namespace crutchgait::nlp {

enum class SolveStatus {
  Optimal,
  Acceptable,
  Infeasible,
  MaximumIterations,
  MaximumCpuTime,
  MaximumWallTime,
  RestorationFailed,
  Interrupted,
  TinyStep,
  DivergingIterates,
  FeasiblePointFound,
  ErrorInStepComputation,
  InvalidNumber,
  TooFewDegreesOfFreedom,
  InvalidProblem,
  InvalidOption,
  InsufficientMemory,
  Error,
};

/// "optimal", "acceptable", "infeasible", "maximum iterations", "restoration failed", "interrupted", ...
std::string statusName(SolveStatus status);
inline bool isSuccess(SolveStatus s) {
  return s == SolveStatus::Optimal || s == SolveStatus::Acceptable;
}

/// Ipopt options passed through verbatim (string, integer and numeric kinds, as Ipopt types them).
class IpoptOptions {
 public:
  IpoptOptions& set(const std::string& name, const std::string& value) { return put(strings_, name, value); }
  IpoptOptions& set(const std::string& name, const char* value) {
    return put(strings_, name, std::string(value));
  }
  IpoptOptions& set(const std::string& name, int value) { return put(integers_, name, value); }
  IpoptOptions& set(const std::string& name, double value) { return put(numbers_, name, value); }
  bool has(const std::string& name) const {
    return strings_.count(name) || integers_.count(name) || numbers_.count(name);
  }
  const std::map<std::string, std::string>& strings() const { return strings_; }
  const std::map<std::string, int>& integers() const { return integers_; }
  const std::map<std::string, double>& numbers() const { return numbers_; }

 private:
  template <class M, class V>
  IpoptOptions& put(M& map, const std::string& name, const V& value) {
    strings_.erase(name);
    integers_.erase(name);
    numbers_.erase(name);
    map[name] = value;
    return *this;
  }
  std::map<std::string, std::string> strings_;
  std::map<std::string, int> integers_;
  std::map<std::string, double> numbers_;
};

/// One line of Ipopt's iteration output.
struct IterationRecord {
  int iteration = 0;
  double objective = 0, primal_infeasibility = 0, dual_infeasibility = 0, barrier_parameter = 0;
  double step_norm = 0, regularization = 0, dual_step = 0, primal_step = 0;
  int line_search_trials = 0;
  bool restoration = false;
};

struct Timing {
  double total = 0.0;           ///< wall time of the solve (s)
  double nlp_evaluation = 0.0;  ///< wall time inside function/derivative evaluations (s)
  double solver = 0.0;          ///< total - nlp_evaluation: Ipopt itself (linear algebra, line search)
  int objective_evaluations = 0, gradient_evaluations = 0, constraint_evaluations = 0;
  int jacobian_evaluations = 0, hessian_evaluations = 0;
};

/// Multipliers to start Ipopt from (a warm start), in the NLP's own units (Ipopt's TNLP interface takes and
/// returns them unscaled, whatever the scaling): one per constraint (lambda), and one per variable for its
/// lower and upper bound (z_L, z_U, non-negative) — what NlpSolution returns.
struct DualStart {
  Eigen::VectorXd constraint_multipliers, lower_bound_multipliers, upper_bound_multipliers;
};

struct SolverOptions {
  IpoptOptions ipopt;
  std::ostream* progress = nullptr;  ///< progress lines every `progress_every` iterations
  int progress_every = 1;
  std::string stop_file;  ///< when this file appears the solve stops ("interrupted")
  /// When this moment passes the solve stops at its next iteration ("wall-time limit reached"). Ipopt
  /// 3.11.9 has no wall-time option (only max_cpu_time, which counts the CPU time of this process and
  /// so runs slower than the clock under contention), so the iteration callback enforces it.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  bool stop_on_signals = true;  ///< SIGINT or SIGTERM during the solve stops it ("interrupted")
  /// Called every iteration; returning false stops the solve ("interrupted").
  std::function<bool(const IterationRecord&)> on_iteration;
  Eigen::VectorXd initial_point;  ///< overrides the NLP's initial point when non-empty
  /// When given, Ipopt starts from these multipliers with its warm-start options (warmStartOptions) under
  /// the pass-through options: an option set in `ipopt` wins.
  std::optional<DualStart> dual_start;
};

struct NlpSolution {
  SolveStatus status = SolveStatus::Error;
  std::string status_text;
  bool success = false;
  std::string stop_reason;  ///< why an interrupted solve stopped ("SIGTERM", "stop file ...", "callback")
  std::string error;        ///< message of an exception raised inside an evaluation, if any
  Eigen::VectorXd x, g, constraint_multipliers, lower_bound_multipliers, upper_bound_multipliers;
  double objective = 0.0;
  int iterations = 0;
  std::vector<IterationRecord> history;
  Timing timing;
  std::string linear_solver;
  std::string hessian_approximation;
};

/// Throws crutchgait::UserError (key "linear_solver") when Ipopt cannot use `linear_solver` here (HSL solvers
/// need libhsl.so, Pardiso libpardiso.so; others are not compiled into this Ipopt).
void checkLinearSolverAvailable(const std::string& linear_solver);

/// Throws crutchgait::UserError, as a solve with `options` would before its first iteration, when Ipopt
/// rejects an option (its name is the key) or cannot use the linear solver; solves nothing.
void checkIpoptOptions(const IpoptOptions& options);

/// The Ipopt options a dual start adds: start from the given point and multipliers, push them off the
/// bounds by little, and begin with a small barrier parameter (the values and what they were measured with
/// are in ipopt_solver.cpp).
IpoptOptions warmStartOptions();

/// Tolerances for a solution accurate to the discretization: Ipopt's defaults (tol 1e-8, constr_viol_tol
/// 1e-4, acceptable_* after 15 iterations) stop with the objective off by 1e-9 to 3e-7 on textbook problems,
/// which hides the convergence of the collocation below that; this preset asks for 1e-12, no early
/// "acceptable" stop and unrelaxed bounds. Start from it and set further options on top.
IpoptOptions accurateToleranceOptions();

/// Throws crutchgait::UserError (key = the option's name) when Ipopt rejects an option or its value, and
/// std::invalid_argument when the initial point or the dual start has the wrong size or a dual start has a
/// negative bound multiplier or a value that is not finite.
NlpSolution solveNlp(transcription::SparseNlp& nlp, const SolverOptions& options = {});

/// The version of the Ipopt library this build uses (e.g. "3.11.9").
std::string ipoptVersion();

}  // namespace crutchgait::nlp
