// `--set key=value` on the command line: a configuration key set over what the file says.
#pragma once

#include <string>
#include <vector>

namespace crutchgait::run {

/// The TOML text `toml` with each `key=value` of `assignments` set (a dotted key of the configuration, a
/// value in TOML syntax: numbers and booleans bare, strings in quotes). Each assignment is checked on its
/// own as a configuration would be, so a UserError names "--set", the key and what was expected, before the
/// merged text is (the caller's parseConfigToml).
std::string withOverrides(const std::string& toml, const std::vector<std::string>& assignments);

}  // namespace crutchgait::run
