#include "crutchgait/run/gait_run.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "crutchgait/gait/solve.hpp"
#include "crutchgait/nlp/ipopt_solver.hpp"
#include "crutchgait/progress_phase.hpp"
#include "crutchgait/run/config_file.hpp"
#include "crutchgait/run/memory_estimate.hpp"
#include "crutchgait/run/reserved_folder.hpp"
#include "crutchgait/run/result_folder.hpp"
#include "crutchgait/stop_signals.hpp"
#include "crutchgait/user_error.hpp"
#include "crutchgait/user_file.hpp"

namespace crutchgait::run {

namespace {

/// The stop file of the run; one that already exists would stop it before it starts.
std::string stopFileOf(const gait::GaitConfig& config, const RunRequest& request) {
  const bool from_request = !request.stop_file.empty();
  const std::string path = from_request ? request.stop_file : config.solver.stop_file;
  std::error_code ec;
  if (!path.empty() && std::filesystem::exists(path, ec))
    throw UserError(from_request ? "" : request.config_file,
                    from_request ? request.stop_file_key : "solver.stop_file", "'" + path + "'",
                    "a file that does not exist yet (the run stops when it appears)");
  return path;
}

/// The configuration key an Ipopt option comes from.
std::string configKeyOf(const std::string& ipopt_option) {
  const std::string own_key = keyOfIpoptOption(ipopt_option);
  return own_key.empty() ? "solver.ipopt." + ipopt_option : own_key;
}

/// Ipopt's options of `config` checked as a solve would check them, errors said of the configuration.
void checkSolverOptions(const gait::GaitConfig& config, const std::string& config_file) {
  try {
    nlp::checkIpoptOptions(gait::ipoptOptionsFor(config));
  } catch (const UserError& e) {
    throw e.relabeled(config_file, e.key() == "ipopt options" ? "solver.ipopt" : configKeyOf(e.key()));
  }
}

/// Ipopt's warm_start_init_point = "yes" needs multipliers to start from, which only a solution guess on
/// the same mesh gives (the solve would refuse it).
void checkWarmStartOption(const gait::GaitConfig& config, const gait::GaitProblem& problem,
                          const std::string& config_file) {
  const auto it = config.solver.ipopt.find("warm_start_init_point");
  if (it == config.solver.ipopt.end() || problem.warm_start) return;
  const std::string* value = std::get_if<std::string>(&it->second);
  if (value && *value == "yes")
    throw UserError(config_file, "solver.ipopt.warm_start_init_point", "'yes'",
                    "'no' here: this run has no multipliers to start from (a solution guess on the same "
                    "mesh gives them)");
}

/// `config` with its files as absolute paths.
gait::GaitConfig withAbsoluteFiles(gait::GaitConfig config, const std::string& base_dir) {
  for (std::string* file : {&config.model.file, &config.guess.file})
    if (!file->empty())
      *file = std::filesystem::absolute(gait::resolveConfigPath(*file, base_dir)).lexically_normal().string();
  return config;
}

bool isResultDocument(const std::string& path) {
  try {
    const nlohmann::json document = nlohmann::json::parse(readUserFile(path, "result.json", kTableFileLimit));
    return document.is_object() && document.contains("format_version") && document.contains("config");
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

/// A stop that came after the solver ended: the result says "interrupted", its stop reason what it was.
void recordLateStop(gait::GaitResult& result, const std::string& signal) {
  if (result.ocp.status == nlp::SolveStatus::Interrupted) return;
  result.ocp.nlp.stop_reason = signal + " after the solve ended (" + result.status() + ")";
  result.ocp.status = nlp::SolveStatus::Interrupted;
  result.ocp.status_text = nlp::statusName(nlp::SolveStatus::Interrupted);
  result.ocp.success = false;
}

}  // namespace

std::string configFileOf(const std::string& path) {
  const std::filesystem::path p(path);
  std::error_code ec;
  if (std::filesystem::is_directory(p, ec)) {
    if (!std::filesystem::exists(p / "config.toml", ec))
      throw UserError(path, "", "",
                      "a configuration file, or a result folder (this folder holds no config.toml)");
    return (p / "config.toml").string();
  }
  if (p.extension() != ".json") return path;
  if (!isResultDocument(path))
    throw UserError(path, "", "",
                    "a configuration (.toml), a result folder or its result.json (with format_version and "
                    "config)");
  return (p.parent_path() / "config.toml").string();
}

std::vector<std::string> checkRun(const gait::GaitConfig& config, const std::string& config_file,
                                  const std::string& base_dir) {
  checkSolverOptions(config, config_file);
  RunRequest request;
  request.config_file = config_file;
  stopFileOf(config, request);
  checkResultDestination(config.output.folder, config.output.overwrite, config_file, "output.folder");
  const std::unique_ptr<gait::GaitProblem> problem = gait::buildGaitProblem(config, base_dir);
  checkWarmStartOption(config, *problem, config_file);
  std::vector<std::string> warnings;
  const std::string memory = memoryWarning(config, base_dir);
  if (!memory.empty()) warnings.push_back(memory);
  return warnings;
}

RunOutcome runGait(const gait::GaitConfig& config, const RunRequest& request) {
  const StopOnSignals stop_on_signals;
  checkSolverOptions(config, request.config_file);
  // Before the folder is claimed: an error in a referenced file is reported before any work.
  const std::string memory = memoryWarning(config, request.base_dir);
  if (!memory.empty() && request.progress) *request.progress << "warning: " << memory << std::endl;
  gait::GaitSolveOptions options;
  options.base_dir = request.base_dir;
  options.progress = request.progress;
  options.progress_every = request.progress_every;
  options.stop_file = stopFileOf(config, request);
  const bool from_request = !request.output.empty();
  const ReservedFolder folder(
      from_request ? request.output : config.output.folder, request.overwrite || config.output.overwrite,
      from_request ? "" : request.config_file, from_request ? request.output_key : "output.folder");
  if (request.progress)
    *request.progress << "result folder: " << folder.path()
                      << (folder.note().empty() ? "" : " (" + folder.note() + ")") << std::endl;
  RunOutcome out;
  out.result = gait::solveGait(withAbsoluteFiles(config, request.base_dir), options);
  if (!memory.empty()) out.result.warnings.insert(out.result.warnings.begin(), memory);
  if (stopSignal() != 0) recordLateStop(out.result, stopSignalName());
  announcePhase(request.progress, RunPhase::Writing, folder.path());
  writeResultFolder(out.result, folder.path());
  out.folder = folder.path();
  out.interrupted = stopSignal() != 0 || out.result.ocp.status == nlp::SolveStatus::Interrupted;
  return out;
}

}  // namespace crutchgait::run
