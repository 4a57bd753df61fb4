// `--set key=value` on the command line: a configuration key set over what the file says.
#pragma once

#include <string>
#include <vector>

namespace crutchgait::run {

/// The TOML text `toml` (the configuration `source`) with each `key=value` of `assignments` set, later
/// ones over earlier ones (a dotted key of the configuration, a value in TOML syntax: numbers and booleans
/// bare, strings in quotes), checked as a configuration: a UserError about an assigned key names "--set",
/// the key and what was expected; one about another key names `source`.
std::string withOverrides(const std::string& toml, const std::vector<std::string>& assignments,
                          const std::string& source);

}  // namespace crutchgait::run
