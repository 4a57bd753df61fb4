// Where the shipped data (models/: model files, MTG parameter sets) is found.
#pragma once

#include <string>
#include <vector>

namespace crutchgait::io {

/// The places to look for the models folder.
struct ModelsSearch {
  std::string environment;  ///< the value of $CRUTCHGAIT_MODELS_DIR ("" = not set)
  std::string executable;   ///< the running program's path ("" = unknown)
  std::string compiled;     ///< the source tree's models/ recorded at build time
};

/// Folders next to an installed program where the package's models are: for `<prefix>/bin/<program>`, first
/// `<prefix>/share/crutchgait/models` (the C++ package, `cmake --install`), then where pip puts them,
/// `<prefix>/lib*/python3*/{site,dist}-packages/crutchgait/models` (a venv, `pip install --user`, a system
/// prefix), sorted, whether they exist or not.
std::vector<std::string> installedModelsCandidates(const std::string& executable);

/// The models folder (a directory holding `mtg/`), searched in this order:
///   1. `environment` if set: it must be a models folder (a wrong setting is an error, never skipped);
///   2. installedModelsCandidates(executable), the first that is a models folder;
///   3. `compiled`, if it is a models folder.
/// Throws crutchgait::UserError (key CRUTCHGAIT_MODELS_DIR) naming every place searched when none is.
std::string findModelsDirectory(const ModelsSearch& search);

/// findModelsDirectory with $CRUTCHGAIT_MODELS_DIR (the Python package sets it to its installed copy),
/// /proc/self/exe and the source tree's models/ recorded at build time.
std::string modelsDirectory();

}  // namespace crutchgait::io
