// Why an NLP is hard at a point: the rank of its active constraints. The active set at x is every equality
// constraint, every inequality constraint within a tolerance of a bound or beyond it, and every variable
// bound within the tolerance or beyond it (a row of the identity); fixed variables (lower = upper) are taken
// out of the problem as Ipopt does by default. The rows are scaled as Ipopt sees them (the NLP's constraint
// and variable scaling) and factorized by a rank-revealing sparse QR of their transpose (SuiteSparseQR, Davis
// 2011): a row that is a combination of earlier rows (constraints in their NLP order after the active bounds)
// is dependent, and Ipopt's Newton systems are singular along it (Ipopt regularizes them with delta_c;
// Waechter & Biegler 2006).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "crutchgait/transcription/sparse_nlp.hpp"

namespace crutchgait::nlp {

/// Multipliers at the point (as Ipopt returns them, unscaled), when known.
struct Multipliers {
  Eigen::VectorXd constraints, lower_bounds, upper_bounds;
};

struct ActiveSetOptions {
  /// A bound is active when the scaled value is beyond it or less than activity_tolerance x max(1, |scaled
  /// bound|) inside it. 1e-6: the points Ipopt ends at stay a barrier-parameter distance inside their active
  /// bounds (mu down to its tolerance, 1e-6 to 1e-8 here).
  double activity_tolerance = 1e-6;
  /// A row is dependent when its norm after the reflections of the earlier rows is at most rank_tolerance x
  /// the largest scaled row norm: 1e-9 is far above the round-off of an exact duplicate (~1e-16) and below
  /// what a Newton step of Ipopt can resolve.
  double rank_tolerance = 1e-9;
  int max_reported = 20;  ///< dependent rows described with their combinations
  int max_terms = 6;      ///< earlier rows named per combination (largest coefficients first)
};

enum class ActiveKind { Equality, ConstraintLower, ConstraintUpper, VariableLower, VariableUpper };
/// "equality", "lower bound", "upper bound", "variable lower bound", "variable upper bound"
std::string activeKindName(ActiveKind kind);

struct CombinationTerm {
  std::string name;    ///< an earlier active row
  double coefficient;  ///< in scaled units
};

struct DependentRow {
  std::string name;  ///< "<constraint>[phase, node]", a boundary constraint, or a variable for a bound
  ActiveKind kind;
  double multiplier = std::numeric_limits<double>::quiet_NaN();  ///< at the point, when known
  /// The earlier rows it is a combination of, largest |coefficient| first (at most max_terms of
  /// `terms_total`; terms contributing at most rank_tolerance x the largest term are round-off, left out).
  /// None: the row is at most the tolerance on the free variables (`norm`), e.g. it involves fixed variables
  /// only.
  std::vector<CombinationTerm> terms;
  int terms_total = 0;
  double norm = 0.0;      ///< of the scaled row on the free variables
  double residual = 0.0;  ///< |row - sum of the terms| / |row| (scaled; 0 when |row| = 0)
};

/// Active bounds of one variable name (the part before '['), over all nodes.
struct ActiveBoundGroup {
  std::string name;
  int lower = 0, upper = 0, fixed = 0;
};

struct ActiveSetDiagnosis {
  int variables = 0, fixed_variables = 0, constraints = 0;
  int equalities = 0, active_inequalities = 0, active_bounds = 0;  ///< active bounds of free variables
  int active_rows = 0;         ///< equalities + active inequalities + active bounds + fixed variables
  int rank = 0;                ///< of the active rows (a fixed variable's row counts one)
  int degrees_of_freedom = 0;  ///< variables - rank
  double largest_row_norm = 0.0, tolerance = 0.0;  ///< scaled; tolerance = rank_tolerance x largest
  std::string largest_row;  ///< the active row of the largest scaled norm (a badly scaled one when >> 1)
  int dependent_count = 0;  ///< active_rows - rank
  std::vector<DependentRow> dependent;   ///< the first max_reported, in row order
  std::vector<ActiveBoundGroup> bounds;  ///< by first appearance in the variable order
  std::string format() const;
};

/// Diagnoses the active set of `nlp` at `x` (size variableCount()). Throws std::invalid_argument for a
/// point of the wrong size.
ActiveSetDiagnosis diagnoseActiveSet(transcription::SparseNlp& nlp, const Eigen::VectorXd& x,
                                     const Multipliers* multipliers = nullptr,
                                     const ActiveSetOptions& options = {});

}  // namespace crutchgait::nlp
