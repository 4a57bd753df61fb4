// crutchgait-solve: the standalone command-line program (no Python needed at run time).
//   crutchgait-solve CONFIG [-o DIR] [--overwrite] [--stop-file FILE] [--set KEY=VALUE]...
//   [--quiet|--verbose]
//                                                    solve and write the result folder (CONFIG: a TOML
//                                                    file, or a result folder or its result.json to re-run)
//   crutchgait-solve --check CONFIG [--set KEY=VALUE]...   validate only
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
#include <stdexcept>
#include <string>
#include <vector>

#include "crutchgait/gait/solve.hpp"
#include "crutchgait/io/reference_models.hpp"
#include "crutchgait/run/config_file.hpp"
#include "crutchgait/run/config_overrides.hpp"
#include "crutchgait/run/diagnosis.hpp"
#include "crutchgait/run/gait_run.hpp"
#include "crutchgait/run/run_summary.hpp"
#include "crutchgait/stop_signals.hpp"

namespace {

constexpr int kUserError = 2;
constexpr int kSolverFailure = 3;

const char* kUsage =
    "usage: crutchgait-solve CONFIG [-o DIR] [--overwrite] [--stop-file FILE] [--set KEY=VALUE]...\n"
    "                        [--quiet | --verbose]\n"
    "       crutchgait-solve --check CONFIG [--set KEY=VALUE]...\n"
    "       crutchgait-solve --diagnose RESULT_OR_CONFIG [--derivatives]\n"
    "       crutchgait-solve --write-reference-models DIR\n"
    "       crutchgait-solve --version\n"
    "CONFIG: a configuration file (TOML), or a result folder or its result.json (re-runs it)\n"
    "--set KEY=VALUE: a configuration key over the file's (TOML value: --set solver.max_iterations=50,\n"
    "                 --set 'gait.pattern=\"three-point\"'); repeatable\n"
    "--quiet: no progress, only the summary; --verbose: a progress line every iteration (default: every "
    "10)\n";

/// A mistake in the arguments: its message, one line (the usage after it where that helps), exit code 2.
struct ArgumentError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// What the command line says besides the CONFIG: the run's request and the configuration's overrides.
struct Options {
  std::string config;
  crutchgait::run::RunRequest request;
  std::vector<std::string> overrides;  ///< --set KEY=VALUE
  bool quiet = false, verbose = false;
};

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

/// The configuration file's, with the --set overrides over it (each checked on its own first).
crutchgait::gait::GaitConfig readConfig(const std::string& path, const std::vector<std::string>& overrides) {
  const crutchgait::gait::GaitConfig config = crutchgait::run::readConfigFile(path);
  if (overrides.empty()) return config;
  return crutchgait::run::parseConfigToml(
      crutchgait::run::withOverrides(crutchgait::run::configToToml(config), overrides, path), path);
}

int solve(Options options) {
  // From before the configuration is read: a stop at any moment is clean.
  const crutchgait::StopOnSignals stop_on_signals;
  const std::string config_path = crutchgait::run::configFileOf(options.config);
  const crutchgait::gait::GaitConfig config = readConfig(config_path, options.overrides);
  crutchgait::run::RunRequest& request = options.request;
  request.config_file = config_path;
  request.base_dir = baseDir(config_path);
  request.progress = options.quiet ? nullptr : &std::cout;
  request.progress_every = options.verbose ? 1 : 10;
  const crutchgait::run::RunOutcome outcome = crutchgait::run::runGait(config, request);
  std::cout << (options.quiet ? "" : "\n") << crutchgait::run::runSummary(outcome.folder);
  return outcome.result.success() && !outcome.interrupted ? 0 : kSolverFailure;
}

int check(const Options& options) {
  const std::string path = crutchgait::run::configFileOf(options.config);
  const auto config = readConfig(path, options.overrides);
  for (const std::string& w : crutchgait::run::checkRun(config, path, baseDir(path)))
    std::cout << "warning: " << w << "\n";
  std::cout << "OK: " << path << " (" << crutchgait::gait::nameOf(config.gait.pattern) << ", "
            << crutchgait::gait::nameOf(config.actuation.type) << ", "
            << (config.model.file.empty() ? crutchgait::gait::nameOf(config.model.dimension)
                                          : config.model.file)
            << ")\n";
  return 0;
}

/// The value after option `args[i]` (advancing i); a UserError when there is none or it is empty.
std::string optionValue(const std::vector<std::string>& args, size_t& i, const std::string& what) {
  if (i + 1 >= args.size()) throw ArgumentError(args[i] + " needs " + what);
  const std::string& value = args[++i];
  if (value.empty()) throw ArgumentError(args[i - 1] + ": value '': expected " + what);
  return value;
}

/// Parses the arguments of a solve (from args[first]) or, with `checking`, of --check.
Options parseOptions(const std::vector<std::string>& args, size_t first, bool checking) {
  Options o;
  for (size_t i = first; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--set") {
      o.overrides.push_back(optionValue(args, i, "a KEY=VALUE"));
    } else if (!checking && (a == "-o" || a == "--output")) {
      o.request.output = optionValue(args, i, "a folder name");
    } else if (!checking && a == "--stop-file") {
      o.request.stop_file = optionValue(args, i, "a file name");
    } else if (!checking && a == "--overwrite") {
      o.request.overwrite = true;
    } else if (!checking && (a == "--quiet" || a == "-q")) {
      o.quiet = true;
    } else if (!checking && (a == "--verbose" || a == "-v")) {
      o.verbose = true;
    } else if (!a.empty() && a[0] == '-') {
      throw ArgumentError(usage("unknown option '" + a + "'" + (checking ? " for --check" : "")));
    } else if (o.config.empty()) {
      o.config = a;
    } else {
      throw ArgumentError("more than one CONFIG given ('" + o.config + "', '" + a + "')");
    }
  }
  if (o.config.empty()) throw ArgumentError(usage("no configuration given"));
  if (o.quiet && o.verbose) throw ArgumentError("--quiet and --verbose: give one of them");
  return o;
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
    if (args[0] == "--check") return check(parseOptions(args, 1, true));
    if (args[0] == "--diagnose") return diagnose(args);
    if (args[0] == "--write-reference-models") {
      if (args.size() != 2) return userError(usage("--write-reference-models takes one DIR"));
      crutchgait::io::writeReferenceModels(args[1]);
      return 0;
    }
    return solve(parseOptions(args, 0, false));
  } catch (const ArgumentError& e) {
    return userError(e.what());
  } catch (const crutchgait::UserError& e) {
    return userError(e.what());
  } catch (const std::exception& e) {  // not the user's mistake: a failure, reported as one (no result)
    std::cerr << "crutchgait-solve: failed: " << e.what() << "\n";
    return kSolverFailure;
  }
}
