// One run of a configuration, as both command-line programs make it: claim the result folder before any
// work, solve, write the folder. SIGINT, SIGTERM and the stop file end it cleanly at any moment: the folder
// is written from the solver's current iterate with status "interrupted".
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "crutchgait/gait/config.hpp"
#include "crutchgait/gait/result.hpp"

namespace crutchgait::run {

struct RunRequest {
  std::string config_file;        ///< names the configuration in errors ("" for text without a file)
  std::string base_dir = ".";     ///< resolves the configuration's relative files
  std::string output;             ///< the result folder; "" = the configuration's output.folder
  std::string output_key = "-o";  ///< how the caller names `output` in errors
  bool overwrite = false;         ///< replace an earlier result (so does the configuration's overwrite)
  std::string stop_file;          ///< "" = the configuration's solver.stop_file
  std::string stop_file_key = "--stop-file";  ///< how the caller names `stop_file` in errors
  std::ostream* progress = nullptr;  ///< "result folder: ..." (and why, when not the one requested), progress
  int progress_every = 10;           ///< a solver progress line every this many iterations
};

struct RunOutcome {
  gait::GaitResult result;
  std::string folder;        ///< where it was written
  bool interrupted = false;  ///< a signal or the stop file ended the run before its end
};

/// The configuration file a run's argument names: `path` itself, or for a result folder or its result.json
/// (a JSON file with format_version and config) the config.toml in that folder, which re-runs it. A .json
/// file that is no result is a UserError.
std::string configFileOf(const std::string& path);

/// What runGait would refuse, found without solving: the problem is built (the model, MTG and guess files
/// are read), Ipopt accepts the options and can use the linear solver, the stop file does not exist yet
/// and the configuration's output folder can be a result folder. A UserError about an Ipopt option names
/// `config_file` and the configuration key it came from. Returns the warnings a run would print before
/// solving (memoryWarning).
std::vector<std::string> checkRun(const gait::GaitConfig& config, const std::string& config_file,
                                  const std::string& base_dir);

/// Claims the result folder (ReservedFolder), solves (gait::solveGait) and writes the folder. The
/// configuration's files (model.file, guess.file) are recorded as absolute paths, so the folder's
/// config.toml re-runs the same problem from any working directory. A stop
/// file that exists before the run, an option Ipopt rejects and every error of ReservedFolder are
/// UserErrors thrown before any work. A signal that comes after the solver ended still gives a result with
/// status "interrupted" (the solver's own status kept in its stop reason).
RunOutcome runGait(const gait::GaitConfig& config, const RunRequest& request);

}  // namespace crutchgait::run
