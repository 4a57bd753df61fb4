// The summary both command-line programs print when a run ends: the solves of the run, status, objective
// breakdown, peak forces, physics checks, warnings, what was not written and the folder. Made from the
// folder's result.json, so the C++ and the Python CLI print the same lines.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace crutchgait::run {

/// The summary of a result.json document written to `folder` (lines ending in '\n').
std::string runSummary(const nlohmann::ordered_json& result_document, const std::string& folder);

/// The summary of the result folder `folder` (its result.json read); a UserError when it has none.
std::string runSummary(const std::string& folder);

}  // namespace crutchgait::run
