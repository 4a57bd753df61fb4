#include "crutchgait/io/paths.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "crutchgait/user_error.hpp"

namespace crutchgait::io {

namespace fs = std::filesystem;

namespace {

bool isModelsFolder(const fs::path& folder) {
  std::error_code ec;
  return !folder.empty() && fs::is_directory(folder / "mtg", ec);
}

/// Entries of `folder` whose name starts with `prefix` (no error if `folder` is missing).
std::vector<fs::path> entriesStartingWith(const fs::path& folder, const std::string& prefix) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().filename().string().rfind(prefix, 0) == 0) out.push_back(it->path());
  return out;
}

std::string runningExecutable() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.string();
}

}  // namespace

std::vector<std::string> installedModelsCandidates(const std::string& executable) {
  if (executable.empty()) return {};
  const fs::path prefix = fs::path(executable).parent_path().parent_path();
  std::vector<std::string> out;
  for (const fs::path& lib : entriesStartingWith(prefix, "lib"))  // lib, lib64
    for (const fs::path& python : entriesStartingWith(lib, "python3"))
      for (const char* packages : {"site-packages", "dist-packages"})
        out.push_back((python / packages / "crutchgait" / "models").string());
  std::sort(out.begin(), out.end());
  out.insert(out.begin(), (prefix / "share" / "crutchgait" / "models").string());
  return out;
}

std::string findModelsDirectory(const ModelsSearch& search) {
  if (!search.environment.empty()) {
    if (isModelsFolder(search.environment)) return search.environment;
    throw UserError("", "CRUTCHGAIT_MODELS_DIR", "'" + search.environment + "'",
                    "a crutchgait models folder (a directory holding mtg/), or the variable unset");
  }
  std::string searched;
  const std::vector<std::string> installed = installedModelsCandidates(search.executable);
  for (const std::string& candidate : installed) {
    if (isModelsFolder(candidate)) return candidate;
    searched += "\n  " + candidate;
  }
  if (installed.size() <= 1 && !search.executable.empty())  // no Python folder under the prefix
    searched += "\n  " + (fs::path(search.executable).parent_path().parent_path() /
                          "lib*/python3*/{site,dist}-packages/crutchgait/models")
                             .string();
  if (isModelsFolder(search.compiled)) return search.compiled;
  searched += "\n  " + search.compiled + " (the source tree at build time)";
  throw UserError::problem(
      "", "CRUTCHGAIT_MODELS_DIR",
      "unset, and the crutchgait models folder (model files, MTG sets) was not found; set "
      "CRUTCHGAIT_MODELS_DIR "
      "to the models/ folder of the source tree, or crutchgait/models of the installed Python package. "
      "Searched:" +
          searched);
}

std::string modelsDirectory() {
  const char* env = std::getenv("CRUTCHGAIT_MODELS_DIR");
  return findModelsDirectory({env ? env : "", runningExecutable(), CRUTCHGAIT_MODELS_DIR});
}

}  // namespace crutchgait::io
