// The models folder search: environment variable, the installed package next to the program, the source
// tree; a clear error naming every place searched.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "crutchgait/io/paths.hpp"
#include "crutchgait/testing/scratch_path.hpp"
#include "crutchgait/user_error.hpp"

namespace fs = std::filesystem;
using crutchgait::io::findModelsDirectory;
using crutchgait::io::installedModelsCandidates;
using crutchgait::io::ModelsSearch;

namespace {

/// A fresh temporary directory, removed at the end of the test.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(crutchgait::testing::scratchPath("crutchgait_paths_" + name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

fs::path makeModelsFolder(const fs::path& folder) {
  fs::create_directories(folder / "mtg");
  return folder;
}

/// A virtual environment layout: <root>/bin/crutchgait-solve and, if `with_models`,
/// <root>/lib/python3.11/site-packages/crutchgait/models/mtg.
std::string fakeVenv(const fs::path& root, bool with_models) {
  fs::create_directories(root / "bin");
  std::ofstream(root / "bin" / "crutchgait-solve") << "";
  fs::create_directories(root / "lib" / "python3.11" / "site-packages");
  if (with_models) makeModelsFolder(root / "lib" / "python3.11" / "site-packages" / "crutchgait" / "models");
  return (root / "bin" / "crutchgait-solve").string();
}

std::string errorOf(const ModelsSearch& search) {
  try {
    (void)findModelsDirectory(search);
  } catch (const crutchgait::UserError& e) {
    CHECK(e.key() == "CRUTCHGAIT_MODELS_DIR");
    return e.what();
  }
  FAIL("expected crutchgait::UserError");
  return "";
}

}  // namespace

TEST_CASE("the environment variable comes first and a wrong one is an error, not skipped") {
  TempDir tmp("env");
  const std::string env = makeModelsFolder(tmp.path / "mine").string();
  const std::string compiled = makeModelsFolder(tmp.path / "source" / "models").string();
  const std::string exe = fakeVenv(tmp.path / "venv", true);
  CHECK(findModelsDirectory({env, exe, compiled}) == env);
  const std::string wrong = (tmp.path / "nowhere").string();
  const std::string message = errorOf({wrong, exe, compiled});
  CHECK(message.find("CRUTCHGAIT_MODELS_DIR: value '" + wrong + "'") != std::string::npos);
  CHECK(message.find("mtg/") != std::string::npos);
}

TEST_CASE("an installed program finds the package's models next to it, before the source tree") {
  TempDir tmp("venv");
  const std::string exe = fakeVenv(tmp.path / "venv", true);
  const std::string compiled = makeModelsFolder(tmp.path / "source" / "models").string();
  const std::string installed =
      (tmp.path / "venv" / "lib" / "python3.11" / "site-packages" / "crutchgait" / "models").string();
  CHECK(findModelsDirectory({"", exe, compiled}) == installed);
  CHECK(findModelsDirectory({"", exe, ""}) == installed);  // no source tree on this machine

  // Debian's system Python: dist-packages, also under lib64.
  fs::create_directories(tmp.path / "usr" / "bin");
  const std::string system_exe = (tmp.path / "usr" / "bin" / "crutchgait-solve").string();
  const fs::path dist = tmp.path / "usr" / "lib64" / "python3.12" / "dist-packages" / "crutchgait" / "models";
  makeModelsFolder(dist);
  CHECK(findModelsDirectory({"", system_exe, compiled}) == dist.string());
}

TEST_CASE("candidates: the C++ package's share/, then every lib*/python3*/{site,dist}-packages, sorted") {
  TempDir tmp("candidates");
  const std::string exe = fakeVenv(tmp.path, false);
  fs::create_directories(tmp.path / "lib" / "python3.9");
  fs::create_directories(tmp.path / "lib" / "perl5");  // not a Python folder
  const auto candidates = installedModelsCandidates(exe);
  const fs::path lib = tmp.path / "lib";
  CHECK(candidates ==
        std::vector<std::string>{(tmp.path / "share" / "crutchgait" / "models").string(),
                                 (lib / "python3.11" / "dist-packages" / "crutchgait" / "models").string(),
                                 (lib / "python3.11" / "site-packages" / "crutchgait" / "models").string(),
                                 (lib / "python3.9" / "dist-packages" / "crutchgait" / "models").string(),
                                 (lib / "python3.9" / "site-packages" / "crutchgait" / "models").string()});
  CHECK(installedModelsCandidates("").empty());
}

TEST_CASE("the source tree is the last place, used when nothing is installed") {
  TempDir tmp("source");
  const std::string exe = fakeVenv(tmp.path / "venv", false);
  const std::string compiled = makeModelsFolder(tmp.path / "source" / "models").string();
  CHECK(findModelsDirectory({"", exe, compiled}) == compiled);
  CHECK(findModelsDirectory({"", "", compiled}) == compiled);
}

TEST_CASE("nothing found: the error names every place searched and how to fix it") {
  TempDir tmp("none");
  const std::string exe = fakeVenv(tmp.path / "venv", false);
  const std::string compiled = (tmp.path / "gone" / "models").string();
  fs::create_directories(tmp.path / "empty_models");  // a folder without mtg/ is not a models folder
  std::string message = errorOf({"", exe, (tmp.path / "empty_models").string()});
  CHECK(message.find("models folder (model files, MTG sets) was not found") != std::string::npos);
  CHECK(message.find("set CRUTCHGAIT_MODELS_DIR") != std::string::npos);
  CHECK(message.find((tmp.path / "venv" / "lib" / "python3.11" / "site-packages" / "crutchgait" / "models")
                         .string()) != std::string::npos);
  CHECK(message.find((tmp.path / "empty_models").string() + " (the source tree at build time)") !=
        std::string::npos);
  // A prefix without any lib*/python3* folder still says where it looked.
  message = errorOf({"", (tmp.path / "bare" / "bin" / "crutchgait-solve").string(), compiled});
  CHECK(message.find((tmp.path / "bare" / "lib*/python3*/{site,dist}-packages/crutchgait/models").string()) !=
        std::string::npos);
  CHECK(message.find(compiled) != std::string::npos);
}
