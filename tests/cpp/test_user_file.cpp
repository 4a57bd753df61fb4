// Files the user names are read only when they are regular files of a plausible size: a folder, a FIFO or
// a device is refused before it is opened (no empty configuration, no hang, no endless read).
#include <doctest/doctest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "crutchgait/testing/scratch_path.hpp"
#include "crutchgait/user_error.hpp"
#include "crutchgait/user_file.hpp"

namespace fs = std::filesystem;
using crutchgait::readUserFile;
using crutchgait::UserError;

namespace {

std::string errorOf(const std::string& path, std::uintmax_t limit = crutchgait::kSmallFileLimit) {
  try {
    readUserFile(path, "configuration file", limit);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a regular file is read whole; anything else is a UserError naming it") {
  const fs::path dir = crutchgait::testing::scratchPath("crutchgait_test_user_file");
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "run.toml") << "[gait]\nstride = 1.0\n";
  CHECK(readUserFile((dir / "run.toml").string(), "configuration file", 100) == "[gait]\nstride = 1.0\n");
  CHECK(errorOf((dir / "missing.toml").string()) ==
        (dir / "missing.toml").string() + ": cannot read the configuration file (no such file)");
  CHECK(errorOf(dir.string()) == dir.string() + ": is a folder, expected a configuration file");
  REQUIRE(::mkfifo((dir / "fifo").c_str(), 0600) == 0);
  CHECK(errorOf((dir / "fifo").string()) ==
        (dir / "fifo").string() + ": is a FIFO, expected a configuration file");
  CHECK(errorOf("/dev/zero") == "/dev/zero: is a device, expected a configuration file");
  CHECK(errorOf((dir / "run.toml").string(), 10) ==
        (dir / "run.toml").string() + ": is 20 bytes, expected a configuration file of at most 10 bytes");
  fs::remove_all(dir);
}
