// The memory a run will take, estimated before it starts from the size of its NLP, so that both command
// lines warn before a run that needs gigabytes (a 2000-interval mesh of degree 10 took 3.9 GB for its
// first iteration) instead of letting it fill the machine.
#pragma once

#include <string>

#include "crutchgait/gait/config.hpp"
#include "crutchgait/ocp/problem.hpp"

namespace crutchgait::run {

/// Runs estimated to need more than this many bytes get a warning before they start.
inline constexpr double kMemoryWarningBytes = 2e9;

struct NlpSize {
  double variables = 0, constraints = 0, jacobian_nonzeros = 0, hessian_nonzeros = 0;
};

/// The size of the NLP `config` transcribes to, found without transcribing its mesh: the same problem is
/// transcribed on two small meshes of the same degree and the counts extrapolated to the configuration's
/// intervals, which is exact (every interval of one degree adds the same variables, constraints and
/// nonzeros; the periodicity and boundary terms are the same on every mesh). A mesh of at most
/// kExactIntervals intervals is transcribed itself. Throws what building the problem throws.
NlpSize nlpSizeOf(const gait::GaitConfig& config, const std::string& base_dir);
inline constexpr int kExactIntervals = 40;

/// At least the size of any transcription of `problem` on `intervals` x `degree`, from its sizes alone (no
/// taping): every collocation point's rows dense in what they may touch (its defects in the interval's
/// states, its own controls and the parameters; its path constraints and the node's Hessian dense in its
/// variables), the boundary rows dense in both endpoints.
NlpSize nlpSizeBound(const ocp::Problem& problem, int intervals, int degree);

/// The peak resident memory [bytes] of an Ipopt solve (MUMPS, exact Hessian) of an NLP of this size,
/// calibrated against measured runs (memory_estimate.cpp says which).
double estimatedPeakBytes(const NlpSize& size);

/// "" or, when the run of `config` is estimated to need more than kMemoryWarningBytes, a warning in words
/// (the estimate, the NLP's size, what to change).
std::string memoryWarning(const gait::GaitConfig& config, const std::string& base_dir);

}  // namespace crutchgait::run
