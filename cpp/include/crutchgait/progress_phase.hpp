// The phases a run announces on its progress stream, one line each: "== building the problem", ...
#pragma once

#include <ostream>
#include <string>

namespace crutchgait {

enum class RunPhase {
  Building,  ///< model, contacts, constraints and guess of the optimal control problem
  Taping,    ///< the transcription records its functions for exact derivatives (CppAD)
  Solving,   ///< Ipopt iterates
  Refining,  ///< mesh refinement between solves (announced once it exists)
  Writing,   ///< the result folder
};

inline const char* phaseName(RunPhase phase) {
  switch (phase) {
    case RunPhase::Building:
      return "building the problem";
    case RunPhase::Taping:
      return "taping the derivatives";
    case RunPhase::Solving:
      return "solving";
    case RunPhase::Refining:
      return "refining the mesh";
    case RunPhase::Writing:
      return "writing the result folder";
  }
  return "";
}

/// "== <phase>[: detail]" on `progress` (nothing when it is null).
inline void announcePhase(std::ostream* progress, RunPhase phase, const std::string& detail = "") {
  if (progress) *progress << "== " << phaseName(phase) << (detail.empty() ? "" : ": " + detail) << std::endl;
}

}  // namespace crutchgait
