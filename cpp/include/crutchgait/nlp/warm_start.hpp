// Warm starts of a transcription from a named NLP iterate: the final iterate of a previous solve, primal and
// dual, with the name of every variable and constraint ("<name>[phase, node]", as Transcription names them)
// and the normalized time of its node.
//
// An entry of the new NLP takes the iterate's values when an entry of the same name sits at the same
// normalized time (or, for t0, tf, parameters and boundary constraints, has no node):
// - the same transcription (same meshes and problem shape) maps completely and exactly: every variable,
//   the controls at their own collocation points included, and every multiplier;
// - a neighbouring problem on the same meshes (another speed, stride or weight) maps completely too;
// - on another mesh the node entries find no partner at the same time (names carry node indices, and
//   node j of another mesh lies elsewhere), so only t0, tf, parameters and the boundary constraints map;
//   the rest of the primal start comes from the transcription's own initial point (its guess, e.g. the
//   previous solution interpolated by guessFromSolution) and the multipliers of the rest are zero.
// The warm start carries the multipliers (a dual start) only when every variable and every constraint found
// its partner: a dual start keeps Ipopt close to its start point (warmStartOptions), which a start without
// the multipliers of the node constraints cannot use.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "crutchgait/nlp/ipopt_solver.hpp"
#include "crutchgait/transcription/transcription.hpp"

namespace crutchgait::nlp {

/// An NLP iterate with the names and node times of its entries.
struct NlpIterate {
  std::vector<std::string> variable_names;
  Eigen::VectorXd variable_times;  ///< normalized node time s in [0, 1] of each variable; NaN = no node
  Eigen::VectorXd x, lower_bound_multipliers, upper_bound_multipliers;
  std::vector<std::string> constraint_names;
  Eigen::VectorXd constraint_times;  ///< as variable_times, per constraint
  Eigen::VectorXd g, constraint_multipliers;

  int variableCount() const { return static_cast<int>(variable_names.size()); }
  int constraintCount() const { return static_cast<int>(constraint_names.size()); }
  bool empty() const { return variable_names.empty(); }
  /// Throws std::invalid_argument naming the vector whose size does not match its names.
  void checkSizes() const;
};

/// The iterate of `solution` (a solve of `transcription`) with the transcription's names and node times.
NlpIterate namedIterate(const transcription::Transcription& transcription, const NlpSolution& solution);

/// A start for `transcription` from `iterate` (see the file comment).
struct WarmStart {
  Eigen::VectorXd x;                   ///< primal start, within the variable bounds
  std::optional<DualStart> dual;       ///< when every variable and constraint found its partner
  int mapped_variables = 0;            ///< variables that took the iterate's value
  int mapped_constraints = 0;          ///< constraints that took the iterate's multiplier
  std::string describe() const;        ///< "warm start: 1234 of 1234 variables, ..." for logs and warnings
  int variables = 0, constraints = 0;  ///< of the new NLP
};

WarmStart warmStartFrom(const transcription::Transcription& transcription, const NlpIterate& iterate);

}  // namespace crutchgait::nlp
