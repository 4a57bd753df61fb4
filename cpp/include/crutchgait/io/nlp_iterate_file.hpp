// The NLP iterate of a result folder, `nlp_iterate.csv`: every variable and constraint of the NLP with its
// name, node time, value and multipliers — what a warm start from the folder needs (nlp/warm_start.hpp).
// Plain CSV, one entry a line, variables first, each in the NLP's order; numbers in the shortest text that
// reads back to the same double, names quoted (they contain ", "):
//
//   kind,name,s,value,lambda,z_L,z_U
//   variable,t0[0],,0,,0,0
//   variable,tf[0],,1.6666666666666667,,0,0
//   variable,"pelvis_tx[0, 3]",0.05,0.06997150103952185,,6.902787021845601e-09,2.7512677863662783e-09
//   constraint,"defect(pelvis_tx)[0, 3]",0.05,1.3877787807814457e-17,0.06549291492081416,,
//   constraint,periodic_pelvis_ty,,0,-1.2618342677584709,,
//
// kind: `variable` or `constraint`; s: the normalized time in [0, 1] of the entry's node (empty for t0, tf,
// parameters and boundary constraints); value: x or g; lambda: the constraint's multiplier (constraints
// only); z_L, z_U: the variable's lower and upper bound multipliers (variables only). Units: the NLP's own
// (unscaled) ones.
#pragma once

#include <string>

#include "crutchgait/nlp/warm_start.hpp"

namespace crutchgait::io {

/// The file's name in a result folder.
inline constexpr const char* kNlpIterateFile = "nlp_iterate.csv";

/// The file's text for an iterate.
std::string nlpIterateCsv(const nlp::NlpIterate& iterate);

/// Reads the file; a UserError names the file, the line and what was expected there.
nlp::NlpIterate readNlpIterateFile(const std::string& path);

}  // namespace crutchgait::io
