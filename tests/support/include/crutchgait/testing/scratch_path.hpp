// A path under the system's temporary directory that belongs to this test process alone: two test runs at
// once (a developer's and CI's, or two work trees) never write into each other's files.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace crutchgait::testing {

/// temp / "<name>-<pid>" (name may carry an extension: "crutchgait_test_mtg_x.toml" -> "..._x-<pid>.toml").
inline std::filesystem::path scratchPath(const std::string& name) {
  const std::filesystem::path p(name);
  return std::filesystem::temp_directory_path() /
         (p.stem().string() + "-" + std::to_string(::getpid()) + p.extension().string());
}

}  // namespace crutchgait::testing
