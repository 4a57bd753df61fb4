// Running a phase's node functions at one node on CppAD's scalar: what the transcription tapes, and what
// other tapes of the same functions (the mesh-error integrator, the gait model's forward dynamics) reuse.
#pragma once

#include "crutchgait/ocp/problem.hpp"

namespace crutchgait::ocp {

/// The outputs of a phase's node functions at one node, NaN where no function wrote.
struct NodeValues {
  Vector<ADScalar> dynamics, path, integrands;
};

/// Calls every node function of `phase` in order, through bounds-checked views: a write outside the
/// declared outputs is a ProblemError naming the phase, the function, the index and the size.
NodeValues evaluateNodeFunctions(const Phase& phase, const NodeInput<ADScalar>& in);

}  // namespace crutchgait::ocp
