#include "crutchgait/nlp/violations.hpp"

#include <algorithm>

namespace crutchgait::nlp {

ViolationSummary worstViolations(const transcription::SparseNlp& nlp, const Eigen::VectorXd& x,
                                 const Eigen::VectorXd& g, int count) {
  ViolationSummary summary;
  std::vector<Violation> all;
  const auto consider = [&](const std::string& name, double v, double lo, double up) {
    const double violation = std::max({lo - v, v - up, 0.0});
    summary.max_violation = std::max(summary.max_violation, violation);
    if (violation > 0.0) all.push_back({name, v, lo, up, violation});
  };
  for (int i = 0; i < nlp.constraintCount(); ++i)
    consider(nlp.constraintName(i), g[i], nlp.constraintLower()[i], nlp.constraintUpper()[i]);
  for (int i = 0; i < nlp.variableCount(); ++i)
    consider(nlp.variableName(i), x[i], nlp.variableLower()[i], nlp.variableUpper()[i]);
  std::sort(all.begin(), all.end(),
            [](const Violation& a, const Violation& b) { return a.violation > b.violation; });
  if (static_cast<int>(all.size()) > count) all.resize(std::max(count, 0));
  summary.worst = std::move(all);
  return summary;
}

}  // namespace crutchgait::nlp
