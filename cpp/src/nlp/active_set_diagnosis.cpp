#include "crutchgait/nlp/active_set_diagnosis.hpp"

#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "column_rank.hpp"

namespace crutchgait::nlp {
namespace {

/// One row of the active set: a constraint (index into g) or a variable bound (index into x).
struct ActiveRow {
  ActiveKind kind;
  int index;
  bool isBound() const { return kind == ActiveKind::VariableLower || kind == ActiveKind::VariableUpper; }
};

Eigen::VectorXd scalingOrOnes(Eigen::VectorXd scaling, int size) {
  return scaling.size() == size ? scaling : Eigen::VectorXd::Ones(size);
}

/// Within the tolerance of a finite lower bound or below it, in scaled units (a violated inequality is
/// active: Ipopt's slack for it sits on the bound).
bool atLower(double value, double bound, double scale, double tolerance) {
  return std::isfinite(bound) &&
         scale * (value - bound) <= tolerance * std::max(1.0, scale * std::fabs(bound));
}

bool atUpper(double value, double bound, double scale, double tolerance) {
  return atLower(-value, -bound, scale, tolerance);
}

void checkSize(const Eigen::VectorXd& v, int expected, const std::string& what) {
  if (v.size() != 0 && v.size() != expected)
    throw std::invalid_argument("active-set diagnosis: " + what + " has " + std::to_string(v.size()) +
                                " entries, expected " + std::to_string(expected));
}

/// The problem as the diagnosis sees it: scaled, fixed variables taken out, active rows in factorization
/// order (active bounds, then constraints in NLP order).
struct ActiveSystem {
  std::vector<ActiveRow> rows;
  std::vector<int> free_index;  ///< per variable: its column among the free variables, -1 when fixed
  int free_variables = 0;
  Eigen::SparseMatrix<double> transpose;  ///< free variables x active rows
};

std::vector<int> freeVariableIndex(transcription::SparseNlp& nlp, int& free_count) {
  std::vector<int> index(nlp.variableCount(), -1);
  free_count = 0;
  for (int j = 0; j < nlp.variableCount(); ++j)
    if (nlp.variableLower()[j] != nlp.variableUpper()[j]) index[j] = free_count++;
  return index;
}

std::vector<ActiveRow> activeRows(transcription::SparseNlp& nlp, const Eigen::VectorXd& x,
                                  const Eigen::VectorXd& g, const std::vector<int>& free_index,
                                  double tolerance) {
  const Eigen::VectorXd sx = scalingOrOnes(nlp.variableScaling(), nlp.variableCount());
  const Eigen::VectorXd sg = scalingOrOnes(nlp.constraintScaling(), nlp.constraintCount());
  std::vector<ActiveRow> rows;
  for (int j = 0; j < nlp.variableCount(); ++j) {
    if (free_index[j] < 0) continue;
    if (atLower(x[j], nlp.variableLower()[j], sx[j], tolerance))
      rows.push_back({ActiveKind::VariableLower, j});
    if (atUpper(x[j], nlp.variableUpper()[j], sx[j], tolerance))
      rows.push_back({ActiveKind::VariableUpper, j});
  }
  for (int i = 0; i < nlp.constraintCount(); ++i) {
    const double lo = nlp.constraintLower()[i], up = nlp.constraintUpper()[i];
    if (lo == up)
      rows.push_back({ActiveKind::Equality, i});
    else if (atLower(g[i], lo, sg[i], tolerance))
      rows.push_back({ActiveKind::ConstraintLower, i});
    else if (atUpper(g[i], up, sg[i], tolerance))
      rows.push_back({ActiveKind::ConstraintUpper, i});
  }
  return rows;
}

/// Scaled Jacobian rows restricted to the free variables: row -> (free column, value).
std::vector<std::vector<std::pair<int, double>>> scaledJacobianRows(transcription::SparseNlp& nlp,
                                                                    const Eigen::VectorXd& x,
                                                                    const std::vector<int>& free_index) {
  const Eigen::VectorXd sx = scalingOrOnes(nlp.variableScaling(), nlp.variableCount());
  const Eigen::VectorXd sg = scalingOrOnes(nlp.constraintScaling(), nlp.constraintCount());
  std::vector<double> values(nlp.jacobianRows().size());
  nlp.jacobianValues(x.data(), values.data());
  std::vector<std::vector<std::pair<int, double>>> rows(nlp.constraintCount());
  for (std::size_t k = 0; k < values.size(); ++k) {
    const int i = nlp.jacobianRows()[k], j = nlp.jacobianCols()[k];
    if (free_index[j] >= 0 && values[k] != 0.0)
      rows[i].emplace_back(free_index[j], sg[i] * values[k] / sx[j]);
  }
  return rows;
}

ActiveSystem activeSystem(transcription::SparseNlp& nlp, const Eigen::VectorXd& x, double tolerance) {
  ActiveSystem s;
  s.free_index = freeVariableIndex(nlp, s.free_variables);
  Eigen::VectorXd g(nlp.constraintCount());
  nlp.constraints(x.data(), g.data());
  s.rows = activeRows(nlp, x, g, s.free_index, tolerance);
  const auto jacobian = scaledJacobianRows(nlp, x, s.free_index);
  std::vector<Eigen::Triplet<double>> entries;
  for (std::size_t c = 0; c < s.rows.size(); ++c) {
    const ActiveRow& row = s.rows[c];
    const int col = static_cast<int>(c);
    if (row.isBound()) {
      entries.emplace_back(s.free_index[row.index], col, 1.0);
      continue;
    }
    for (const auto& [j, v] : jacobian[row.index]) entries.emplace_back(j, col, v);
  }
  s.transpose.resize(s.free_variables, static_cast<Eigen::Index>(s.rows.size()));
  s.transpose.setFromTriplets(entries.begin(), entries.end());
  return s;
}

std::string rowName(transcription::SparseNlp& nlp, const ActiveRow& row) {
  return row.isBound() ? nlp.variableName(row.index) : nlp.constraintName(row.index);
}

double multiplierOf(const ActiveRow& row, const Multipliers* m) {
  const double unknown = std::numeric_limits<double>::quiet_NaN();
  if (!m) return unknown;
  const auto at = [&](const Eigen::VectorXd& v) { return v.size() > row.index ? v[row.index] : unknown; };
  switch (row.kind) {
    case ActiveKind::VariableLower:
      return at(m->lower_bounds);
    case ActiveKind::VariableUpper:
      return at(m->upper_bounds);
    default:
      return at(m->constraints);
  }
}

double relativeResidual(const Eigen::SparseMatrix<double>& a, int column,
                        const std::vector<std::pair<int, double>>& combination) {
  Eigen::VectorXd residual = a.col(column);
  for (const auto& [c, coefficient] : combination) residual -= coefficient * Eigen::VectorXd(a.col(c));
  const double norm = a.col(column).norm();
  return norm > 0.0 ? residual.norm() / norm : 0.0;
}

/// The terms of a combination that matter: contribution |c_i| |a_i| above the relative tolerance x the
/// largest contribution (back substitution leaves round-off coefficients on every earlier row it touches).
std::vector<std::pair<int, double>> significantTerms(const Eigen::SparseMatrix<double>& a,
                                                     std::vector<std::pair<int, double>> combination,
                                                     double relative_tolerance) {
  std::vector<double> contribution;
  double largest = 0.0;
  for (const auto& [c, coefficient] : combination) {
    contribution.push_back(std::fabs(coefficient) * a.col(c).norm());
    largest = std::max(largest, contribution.back());
  }
  std::vector<std::pair<int, double>> kept;
  for (std::size_t t = 0; t < combination.size(); ++t)
    if (contribution[t] > relative_tolerance * largest) kept.push_back(combination[t]);
  std::sort(kept.begin(), kept.end(),
            [](const auto& x, const auto& y) { return std::fabs(x.second) > std::fabs(y.second); });
  return kept;
}

DependentRow describeDependent(transcription::SparseNlp& nlp, const ActiveSystem& s, const ColumnRank& rank,
                               int column, const Multipliers* multipliers, const ActiveSetOptions& options) {
  const ActiveRow& row = s.rows[column];
  DependentRow d{rowName(nlp, row), row.kind, multiplierOf(row, multipliers), {}, 0, 0.0, 0.0};
  d.norm = s.transpose.col(column).norm();
  const auto combination =
      significantTerms(s.transpose, earlierCombination(rank, column), options.rank_tolerance);
  d.residual = relativeResidual(s.transpose, column, combination);
  d.terms_total = static_cast<int>(combination.size());
  for (const auto& [c, coefficient] : combination) {
    if (static_cast<int>(d.terms.size()) == options.max_terms) break;
    d.terms.push_back({rowName(nlp, s.rows[c]), coefficient});
  }
  return d;
}

std::string groupName(const std::string& name) {
  return name.substr(0, name.find('['));
}

std::vector<ActiveBoundGroup> boundGroups(transcription::SparseNlp& nlp, const ActiveSystem& s) {
  std::vector<ActiveBoundGroup> groups;
  std::map<std::string, std::size_t> position;
  const auto group = [&](int variable) -> ActiveBoundGroup& {
    const std::string name = groupName(nlp.variableName(variable));
    const auto [it, inserted] = position.emplace(name, groups.size());
    if (inserted) groups.push_back({name});
    return groups[it->second];
  };
  for (int j = 0; j < nlp.variableCount(); ++j)
    if (s.free_index[j] < 0) ++group(j).fixed;
  for (const ActiveRow& row : s.rows) {
    if (row.kind == ActiveKind::VariableLower) ++group(row.index).lower;
    if (row.kind == ActiveKind::VariableUpper) ++group(row.index).upper;
  }
  return groups;
}

void countRows(const ActiveSystem& s, ActiveSetDiagnosis& d) {
  for (const ActiveRow& row : s.rows) {
    if (row.isBound())
      ++d.active_bounds;
    else if (row.kind == ActiveKind::Equality)
      ++d.equalities;
    else
      ++d.active_inequalities;
  }
}

}  // namespace

std::string activeKindName(ActiveKind kind) {
  switch (kind) {
    case ActiveKind::Equality:
      return "equality";
    case ActiveKind::ConstraintLower:
      return "lower bound";
    case ActiveKind::ConstraintUpper:
      return "upper bound";
    case ActiveKind::VariableLower:
      return "variable lower bound";
    case ActiveKind::VariableUpper:
      return "variable upper bound";
  }
  return "unknown";
}

ActiveSetDiagnosis diagnoseActiveSet(transcription::SparseNlp& nlp, const Eigen::VectorXd& x,
                                     const Multipliers* multipliers, const ActiveSetOptions& options) {
  if (x.size() != nlp.variableCount())
    throw std::invalid_argument("active-set diagnosis: point has " + std::to_string(x.size()) +
                                " entries, expected " + std::to_string(nlp.variableCount()));
  if (multipliers) {
    checkSize(multipliers->constraints, nlp.constraintCount(), "constraint multipliers");
    checkSize(multipliers->lower_bounds, nlp.variableCount(), "lower-bound multipliers");
    checkSize(multipliers->upper_bounds, nlp.variableCount(), "upper-bound multipliers");
  }
  const ActiveSystem s = activeSystem(nlp, x, options.activity_tolerance);
  const ColumnRank rank = columnRank(s.transpose, options.rank_tolerance);

  ActiveSetDiagnosis d;
  d.variables = nlp.variableCount();
  d.constraints = nlp.constraintCount();
  d.fixed_variables = d.variables - s.free_variables;
  countRows(s, d);
  d.active_rows = static_cast<int>(s.rows.size()) + d.fixed_variables;
  d.rank = rank.rank + d.fixed_variables;
  d.degrees_of_freedom = d.variables - d.rank;
  d.largest_row_norm = rank.largest_column_norm;
  d.tolerance = rank.tolerance;
  if (rank.largest_column >= 0) d.largest_row = rowName(nlp, s.rows[rank.largest_column]);
  d.dependent_count = static_cast<int>(rank.dead.size());
  for (int column : rank.dead) {
    if (static_cast<int>(d.dependent.size()) == options.max_reported) break;
    d.dependent.push_back(describeDependent(nlp, s, rank, column, multipliers, options));
  }
  d.bounds = boundGroups(nlp, s);
  return d;
}

std::string ActiveSetDiagnosis::format() const {
  std::ostringstream os;
  os << std::setprecision(4);
  os << "active set: " << active_rows << " rows (" << equalities << " equalities, " << active_inequalities
     << " active inequalities, " << active_bounds << " active bounds, " << fixed_variables
     << " fixed variables) of " << variables << " variables and " << constraints << " constraints\n";
  os << "  rank " << rank << " (SuiteSparseQR, tolerance " << tolerance << " = relative tolerance x largest "
     << "scaled row norm " << largest_row_norm << " of " << largest_row
     << "), dependent rows: " << dependent_count << "\n";
  os << "  degrees of freedom: " << variables << " variables - rank " << rank << " = " << degrees_of_freedom
     << "\n";
  if (!dependent.empty()) os << "dependent rows (each a combination of earlier active rows, scaled):\n";
  for (const DependentRow& r : dependent) {
    os << "  " << r.name << " (" << activeKindName(r.kind) << ")";
    if (!std::isnan(r.multiplier)) os << ", multiplier " << r.multiplier;
    if (r.terms.empty()) {
      os << ": row norm " << r.norm << " on the free variables ("
         << (r.norm == 0.0 ? "fixed variables only" : "below the tolerance") << ")\n";
      continue;
    }
    os << " =";
    for (std::size_t t = 0; t < r.terms.size(); ++t)
      os << (t == 0 ? " " : " + ") << r.terms[t].coefficient << " x " << r.terms[t].name;
    if (r.terms_total > static_cast<int>(r.terms.size()))
      os << " + " << r.terms_total - static_cast<int>(r.terms.size()) << " more";
    os << " (relative residual " << r.residual << ")\n";
  }
  if (dependent_count > static_cast<int>(dependent.size()))
    os << "  ... and " << dependent_count - static_cast<int>(dependent.size()) << " more dependent rows\n";
  if (!bounds.empty()) os << "active bounds by variable (lower / upper / fixed):\n";
  for (const ActiveBoundGroup& b : bounds)
    os << "  " << b.name << ": " << b.lower << " / " << b.upper << " / " << b.fixed << "\n";
  return os.str();
}

}  // namespace crutchgait::nlp
