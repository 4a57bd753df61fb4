// crutchgait-solve: the standalone command-line program (no Python needed at run time).
//   crutchgait-solve CONFIG [-o DIR] [--overwrite] [--stop-file FILE]
//                                                    solve and write the result folder (CONFIG: a TOML
//                                                    file, or a result folder or its result.json to re-run)
//   crutchgait-solve --check CONFIG                  validate only
//   crutchgait-solve --diagnose RESULT_OR_CONFIG [--derivatives]
//                                                    why it fails: violations, dependent constraints, bounds
//   crutchgait-solve --write-reference-models DIR    regenerate the shipped model files
// Exit codes: 0 success (converged and every physics check passed; --diagnose: it ran, whatever it
// found), 2 user error (arguments, configuration, a result folder that cannot be used: reported before any
// work), 3 no success: the solver did not converge, converged to a result that fails a physics check, or the
// run was interrupted (SIGINT, SIGTERM or the stop file: the folder is written from the current iterate
// with status "interrupted"; a second signal ends the program at once) or reached solver.max_wall_time
// (status "wall-time limit reached"). With 0 and 3 the result folder is written, with its status. An
// error that is no mistake of the user is one line "failed: ..." with exit code 3 too.
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "crutchgait/gait/physics_checks.hpp"
#include "crutchgait/gait/solve.hpp"
#include "crutchgait/io/reference_models.hpp"
#include "crutchgait/run/config_file.hpp"
#include "crutchgait/run/diagnosis.hpp"
#include "crutchgait/run/gait_run.hpp"
#include "crutchgait/stop_signals.hpp"

namespace {

constexpr int kUserError = 2;
constexpr int kSolverFailure = 3;

const char* kUsage =
    "usage: crutchgait-solve CONFIG [-o DIR] [--overwrite] [--stop-file FILE]\n"
    "       crutchgait-solve --check CONFIG\n"
    "       crutchgait-solve --diagnose RESULT_OR_CONFIG [--derivatives]\n"
    "       crutchgait-solve --write-reference-models DIR\n"
    "       crutchgait-solve --version\n"
    "CONFIG: a configuration file (TOML), or a result folder or its result.json (re-runs it)\n";

int userError(const std::string& message) {
  std::cerr << "crutchgait-solve: " << message << "\n";
  return kUserError;
}

/// A mistake in the arguments, in one line that points to the usage.
std::string usage(const std::string& mistake) {
  return mistake + " (see crutchgait-solve --help)";
}

std::string baseDir(const std::string& config_path) {
  const std::filesystem::path parent = std::filesystem::path(config_path).parent_path();
  return parent.empty() ? "." : parent.string();
}

void printSummary(const crutchgait::gait::GaitResult& r, const std::string& folder) {
  if (r.stages.size() > 1)
    std::cout << "\nsolves of this run:\n" << crutchgait::gait::describeStages(r.stages);
  std::cout << "\nstatus: " << r.status() << " after " << r.totalIterations() << " iterations, "
            << r.totalSolveSeconds() << " s (NLP evaluation " << r.ocp.nlp.timing.nlp_evaluation << " s)\n";
  std::cout << "objective " << r.ocp.objective << " =";
  for (const auto& t : r.ocp.objective_terms) std::cout << " " << t.name << " " << t.value;
  std::cout << "\npeak vertical force [body weights]:";
  for (const auto& c : r.contacts)
    std::cout << " " << c.name << " " << c.force.col(1).maxCoeff() / r.body_weight_n;
  std::cout << "\n" << crutchgait::gait::physicsSummary(r.physics_checks);
  for (const std::string& w : r.warnings) std::cout << "\nwarning: " << w;
  std::cout << "\nresult: " << folder << "\n";
}

int solve(const std::string& argument, crutchgait::run::RunRequest request) {
  // From before the configuration is read: a stop at any moment is clean.
  const crutchgait::StopOnSignals stop_on_signals;
  const std::string config_path = crutchgait::run::configFileOf(argument);
  const crutchgait::gait::GaitConfig config = crutchgait::run::readConfigFile(config_path);
  request.config_file = config_path;
  request.base_dir = baseDir(config_path);
  request.progress = &std::cout;
  const crutchgait::run::RunOutcome outcome = crutchgait::run::runGait(config, request);
  printSummary(outcome.result, outcome.folder);
  return outcome.result.success() && !outcome.interrupted ? 0 : kSolverFailure;
}

/// --diagnose RESULT_OR_CONFIG [--derivatives]: the report of run::diagnose.
int diagnose(const std::vector<std::string>& args) {
  std::string path;
  crutchgait::run::DiagnoseOptions options;
  for (size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--derivatives")
      options.derivatives = true;
    else if (!args[i].empty() && args[i][0] == '-')
      return userError(usage("unknown option '" + args[i] + "' for --diagnose"));
    else if (path.empty())
      path = args[i];
    else
      return userError("--diagnose takes one RESULT_OR_CONFIG ('" + path + "', '" + args[i] + "' given)");
  }
  if (path.empty()) return userError(usage("--diagnose needs a RESULT_OR_CONFIG"));
  std::cout << crutchgait::run::diagnose(path, options).format();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty()) return userError(usage("no configuration given"));
    if (args[0] == "--help" || args[0] == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (args[0] == "--version") {
      std::cout << "crutchgait-solve " << CRUTCHGAIT_VERSION << "\n";
      return 0;
    }
    if (args[0] == "--check") {
      if (args.size() != 2) return userError(usage("--check takes one CONFIG"));
      const std::string path = crutchgait::run::configFileOf(args[1]);
      const auto config = crutchgait::run::readConfigFile(path);
      for (const std::string& w : crutchgait::run::checkRun(config, path, baseDir(path)))
        std::cout << "warning: " << w << "\n";
      std::cout << "OK: " << path << " (" << crutchgait::gait::nameOf(config.gait.pattern) << ", "
                << crutchgait::gait::nameOf(config.actuation.type) << ", "
                << (config.model.file.empty() ? crutchgait::gait::nameOf(config.model.dimension)
                                              : config.model.file)
                << ")\n";
      return 0;
    }
    if (args[0] == "--diagnose") return diagnose(args);
    if (args[0] == "--write-reference-models") {
      if (args.size() != 2) return userError(usage("--write-reference-models takes one DIR"));
      crutchgait::io::writeReferenceModels(args[1]);
      return 0;
    }
    std::string config;
    crutchgait::run::RunRequest request;
    for (size_t i = 0; i < args.size(); ++i) {
      if (args[i] == "-o" || args[i] == "--output") {
        if (i + 1 >= args.size()) return userError("-o needs a DIR");
        request.output = args[++i];
        if (request.output.empty()) return userError("-o: value '': expected a folder name");
      } else if (args[i] == "--stop-file") {
        if (i + 1 >= args.size()) return userError("--stop-file needs a FILE");
        request.stop_file = args[++i];
        if (request.stop_file.empty()) return userError("--stop-file: value '': expected a file name");
      } else if (args[i] == "--overwrite") {
        request.overwrite = true;
      } else if (!args[i].empty() && args[i][0] == '-') {
        return userError(usage("unknown option '" + args[i] + "'"));
      } else if (config.empty()) {
        config = args[i];
      } else {
        return userError("more than one CONFIG given ('" + config + "', '" + args[i] + "')");
      }
    }
    if (config.empty()) return userError(usage("no configuration given"));
    return solve(config, request);
  } catch (const crutchgait::UserError& e) {
    return userError(e.what());
  } catch (const std::exception& e) {  // not the user's mistake: a failure, reported as one (no result)
    std::cerr << "crutchgait-solve: failed: " << e.what() << "\n";
    return kSolverFailure;
  }
}
