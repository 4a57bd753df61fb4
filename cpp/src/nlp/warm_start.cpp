#include "crutchgait/nlp/warm_start.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace crutchgait::nlp {
namespace {

constexpr double kNoNode = std::numeric_limits<double>::quiet_NaN();
/// Node times of the same mesh agree to rounding (they are recomputed from the mesh, or read back from text).
constexpr double kSameTime = 1e-12;

/// Normalized node times of every variable and constraint of a transcription (NaN: no node).
struct NodeTimes {
  Eigen::VectorXd variables, constraints;
};

NodeTimes nodeTimes(const transcription::Transcription& tr) {
  NodeTimes t{Eigen::VectorXd::Constant(tr.variableCount(), kNoNode),
              Eigen::VectorXd::Constant(tr.constraintCount(), kNoNode)};
  const ocp::Problem& problem = tr.problem();
  for (int p = 0; p < problem.phaseCount(); ++p) {
    const ocp::Phase& phase = problem.phase(p);
    const int nx = static_cast<int>(phase.states().size()), nu = static_cast<int>(phase.controls().size());
    const int nc = static_cast<int>(phase.pathConstraints().size());
    const std::vector<double>& s = tr.nodeFractions(p);
    const int M = tr.collocationPoints(p);
    for (int j = 0; j <= M; ++j) {
      for (int i = 0; i < nx; ++i) t.variables[tr.stateVariable(p, j, i)] = s[j];
      if (j == M) continue;
      for (int i = 0; i < nu; ++i) t.variables[tr.controlVariable(p, j, i)] = s[j];
      for (int i = 0; i < nx; ++i) t.constraints[tr.defectConstraint(p, j, i)] = s[j];
      for (int i = 0; i < nc; ++i) t.constraints[tr.pathConstraint(p, j, i)] = s[j];
    }
  }
  return t;
}

bool sameTime(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || std::fabs(a - b) <= kSameTime;
}

/// For each entry of the new NLP, its partner in the iterate (-1: none).
std::vector<int> partners(const std::vector<std::string>& old_names, const Eigen::VectorXd& old_times,
                          int count, const std::function<std::string(int)>& name_of,
                          const Eigen::VectorXd& new_times) {
  std::unordered_map<std::string, int> index;
  index.reserve(old_names.size());
  for (std::size_t i = 0; i < old_names.size(); ++i) index.emplace(old_names[i], static_cast<int>(i));
  std::vector<int> out(count, -1);
  for (int i = 0; i < count; ++i) {
    const auto it = index.find(name_of(i));
    if (it != index.end() && sameTime(old_times[it->second], new_times[i])) out[i] = it->second;
  }
  return out;
}

void requireSize(Eigen::Index size, int expected, const std::string& what, const std::string& names) {
  if (size != expected)
    throw std::invalid_argument("NLP iterate: " + what + " has " + std::to_string(size) + " entries for " +
                                std::to_string(expected) + " " + names);
}

}  // namespace

void NlpIterate::checkSizes() const {
  const int n = variableCount(), m = constraintCount();
  requireSize(variable_times.size(), n, "variable_times", "variable names");
  requireSize(x.size(), n, "x", "variable names");
  requireSize(lower_bound_multipliers.size(), n, "lower_bound_multipliers", "variable names");
  requireSize(upper_bound_multipliers.size(), n, "upper_bound_multipliers", "variable names");
  requireSize(constraint_times.size(), m, "constraint_times", "constraint names");
  requireSize(g.size(), m, "g", "constraint names");
  requireSize(constraint_multipliers.size(), m, "constraint_multipliers", "constraint names");
}

NlpIterate namedIterate(const transcription::Transcription& tr, const NlpSolution& solution) {
  NlpIterate it;
  const NodeTimes times = nodeTimes(tr);
  for (int i = 0; i < tr.variableCount(); ++i) it.variable_names.push_back(tr.variableName(i));
  for (int i = 0; i < tr.constraintCount(); ++i) it.constraint_names.push_back(tr.constraintName(i));
  it.variable_times = times.variables;
  it.constraint_times = times.constraints;
  it.x = solution.x;
  it.lower_bound_multipliers = solution.lower_bound_multipliers;
  it.upper_bound_multipliers = solution.upper_bound_multipliers;
  it.g = solution.g;
  it.constraint_multipliers = solution.constraint_multipliers;
  it.checkSizes();
  return it;
}

WarmStart warmStartFrom(const transcription::Transcription& tr, const NlpIterate& iterate) {
  iterate.checkSizes();
  const NodeTimes times = nodeTimes(tr);
  const int n = tr.variableCount(), m = tr.constraintCount();
  const std::vector<int> var = partners(
      iterate.variable_names, iterate.variable_times, n, [&](int i) { return tr.variableName(i); },
      times.variables);
  const std::vector<int> con = partners(
      iterate.constraint_names, iterate.constraint_times, m, [&](int i) { return tr.constraintName(i); },
      times.constraints);
  WarmStart w;
  w.variables = n;
  w.constraints = m;
  w.x = tr.initialPoint();
  DualStart dual{Eigen::VectorXd::Zero(m), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  for (int i = 0; i < n; ++i) {
    if (var[i] < 0) continue;
    w.x[i] = std::clamp(iterate.x[var[i]], tr.variableLower()[i], tr.variableUpper()[i]);
    dual.lower_bound_multipliers[i] = iterate.lower_bound_multipliers[var[i]];
    dual.upper_bound_multipliers[i] = iterate.upper_bound_multipliers[var[i]];
    ++w.mapped_variables;
  }
  for (int i = 0; i < m; ++i) {
    if (con[i] < 0) continue;
    dual.constraint_multipliers[i] = iterate.constraint_multipliers[con[i]];
    ++w.mapped_constraints;
  }
  if (w.mapped_variables == n && w.mapped_constraints == m) w.dual = std::move(dual);
  return w;
}

std::string WarmStart::describe() const {
  return "warm start: " + std::to_string(mapped_variables) + " of " + std::to_string(variables) +
         " variables and " + std::to_string(mapped_constraints) + " of " + std::to_string(constraints) +
         " constraints from the previous iterate" +
         (dual ? ", with its multipliers" : ", primal only (multipliers need every entry)");
}

}  // namespace crutchgait::nlp
