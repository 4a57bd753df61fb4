// The result folder of a crutch-gait run: OpenSim motion/storage files, the GRF as OpenSim external loads,
// the model (.osim and TOML), CSV twins of every table, the configuration that re-runs it, and result.json
// with status, history, objective breakdown and summary figures. Layout and columns: docs/results.md.
#pragma once

#include <string>
#include <vector>

#include "crutchgait/gait/result.hpp"

namespace crutchgait::run {

/// Version of the folder layout written by writeResultFolder (result.json "format_version"). Readers refuse
/// versions above the one they know; it goes up whenever a file, a column or a key changes meaning.
constexpr int kResultFormatVersion = 2;

/// Write every file of the result folder into `dir` (created if needed; files of the same name are
/// replaced — claim `dir` with ReservedFolder). Each file is written under a temporary name and renamed, and
/// result.json comes last: a folder with result.json is complete. Throws std::runtime_error naming the file
/// on a write failure and std::invalid_argument naming the table when a trajectory does not match
/// `result.time`.
void writeResultFolder(const gait::GaitResult& result, const std::string& dir);

/// The mesh error's intervals as result.json → mesh_error → intervals has them (a JSON array, as text): the
/// one list of their fields, for the folder and for Python.
std::string intervalErrorsJson(const std::vector<nlp::IntervalError>& errors);

/// result.json as text (pretty-printed), as writeResultFolder writes it; `files` lists the folder's files.
std::string resultJson(const gait::GaitResult& result, const std::vector<std::string>& files);

}  // namespace crutchgait::run
