#include "crutchgait/run/diagnosis.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "crutchgait/gait/guess.hpp"
#include "crutchgait/gait/problem.hpp"
#include "crutchgait/nlp/warm_start.hpp"
#include "crutchgait/run/config_file.hpp"
#include "crutchgait/transcription/transcription.hpp"
#include "crutchgait/user_error.hpp"

namespace crutchgait::run {
namespace {

namespace fs = std::filesystem;

const char* kExpected =
    "a result folder (with config.toml, states.sto and controls.sto), its result.json, or a "
    "configuration file (.toml)";

/// What a path names: a configuration file, and the result folder it belongs to (if it is one).
struct Subject {
  fs::path config_file;
  std::optional<fs::path> folder;
};

Subject resultFolderSubject(const std::string& path, const fs::path& folder) {
  for (const char* file : {"config.toml", "states.sto", "controls.sto"})
    if (!fs::is_regular_file(folder / file))
      throw UserError::problem(
          path, "", std::string("not a result folder: it has no ") + file + " (expected " + kExpected + ")");
  return {folder / "config.toml", folder};
}

Subject locate(const std::string& path) {
  const fs::path p(path);
  if (!fs::exists(p))
    throw UserError::problem(path, "", std::string("no such file or folder (expected ") + kExpected + ")");
  if (fs::is_directory(p)) return resultFolderSubject(path, p);
  if (p.filename() == "result.json")
    return resultFolderSubject(path, p.parent_path().empty() ? "." : p.parent_path());
  return {p, std::nullopt};
}

std::string baseDir(const fs::path& config_file) {
  const fs::path parent = config_file.parent_path();
  return parent.empty() ? "." : parent.string();
}

/// The outcome the folder recorded (result.json), to compare with the rebuilt point.
void readRecordedOutcome(const fs::path& folder, Diagnosis& d) {
  std::ifstream in(folder / "result.json");
  if (!in) return;  // the tables and config.toml suffice to rebuild the point
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) return;
  if (j.contains("status") && j["status"].is_string()) d.status = j["status"].get<std::string>();
  if (j.contains("objective") && j["objective"].is_number())
    d.recorded_objective = j["objective"].get<double>();
}

/// The point diagnosed: the NLP variables, their multipliers when the source has them, and its description.
struct Point {
  Eigen::VectorXd x;
  std::optional<nlp::Multipliers> multipliers;
  std::string description;
};

/// The transcription's start: a folder's exact final NLP iterate with its multipliers (nlp_iterate.csv), or
/// its tables through the solution guess (folders written before that file existed), or the
/// configuration's initial guess.
Point startingPoint(transcription::Transcription& tr, const Subject& subject, const gait::GaitConfig& config,
                    const gait::GaitProblem& problem) {
  if (!subject.folder)
    return {tr.initialPoint(), std::nullopt,
            "the initial guess (guess.type = \"" + gait::nameOf(config.guess.type) + "\"), not a solution"};
  if (const auto iterate = gait::solutionIterate(problem, subject.folder->string())) {
    const nlp::WarmStart start = nlp::warmStartFrom(tr, *iterate);
    if (start.dual)
      return {start.x,
              nlp::Multipliers{start.dual->constraint_multipliers, start.dual->lower_bound_multipliers,
                               start.dual->upper_bound_multipliers},
              "the final iterate of the result folder, with its multipliers (nlp_iterate.csv)"};
  }
  return {tr.initialPoint(), std::nullopt,
          "the final iterate of the result folder (states.sto, controls.sto on its mesh)"};
}

}  // namespace

Diagnosis diagnose(const std::string& result_or_config, const DiagnoseOptions& options) {
  const Subject subject = locate(result_or_config);
  gait::GaitConfig config = readConfigFile(subject.config_file.string());
  // A result folder's own iterate replaces whatever guess its configuration asked for.
  if (subject.folder) config.guess = gait::GuessConfig{};
  const std::unique_ptr<gait::GaitProblem> problem =
      gait::buildGaitProblem(config, baseDir(subject.config_file));
  const ocp::Guess guess =
      subject.folder ? gait::solutionGuess(*problem, subject.folder->string()) : problem->guess;
  transcription::TranscriptionOptions transcription_options;
  transcription_options.scaling = problem->scaling;
  transcription::Transcription tr(problem->ocp, {problem->mesh}, guess, transcription_options);
  const Point point = startingPoint(tr, subject, config, *problem);

  Diagnosis d;
  d.path = result_or_config;
  d.point = point.description;
  if (subject.folder) readRecordedOutcome(*subject.folder, d);
  d.warnings = tr.warnings();
  d.objective = tr.objective(point.x.data());
  Eigen::VectorXd g(tr.constraintCount());
  tr.constraints(point.x.data(), g.data());
  d.violations = nlp::worstViolations(tr, point.x, g, options.worst_violations);
  d.active_set = nlp::diagnoseActiveSet(tr, point.x, point.multipliers ? &*point.multipliers : nullptr,
                                        options.active_set);
  if (options.derivatives) d.derivatives = nlp::checkDerivatives(tr, point.x, options.derivative_check);
  return d;
}

std::string Diagnosis::format() const {
  std::ostringstream os;
  os << std::setprecision(6);
  os << "diagnosis of " << path << "\n";
  os << "point: " << point << "\n";
  if (!status.empty()) os << "recorded status: " << status << "\n";
  os << "objective " << objective;
  if (!std::isnan(recorded_objective)) os << " (recorded " << recorded_objective << ")";
  os << "\n";
  for (const std::string& w : warnings) os << "warning: " << w << "\n";
  os << "worst violations (max " << violations.max_violation << "):\n";
  if (violations.worst.empty()) os << "  none\n";
  for (const nlp::Violation& v : violations.worst)
    os << "  " << v.name << " = " << v.value << " not in [" << v.lower << ", " << v.upper << "] by "
       << v.violation << "\n";
  os << active_set.format();
  if (derivatives) os << derivatives->format();
  return os.str();
}

}  // namespace crutchgait::run
