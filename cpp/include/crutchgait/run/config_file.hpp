// The TOML problem file: one validator, used by the C++ program and by Python alike. Every mistake is
// reported before any solving as a crutchgait::UserError naming the file, the key path, the value and what
// was expected.
#pragma once

#include <string>
#include <vector>

#include "crutchgait/gait/config.hpp"
#include "crutchgait/user_error.hpp"

namespace crutchgait::run {

/// Parse and validate TOML text; `source` names it in errors (a file path, or e.g. "<python>").
gait::GaitConfig parseConfigToml(const std::string& text, const std::string& source);
/// Read and validate a file; a missing or unreadable file, or one that is no regular file of at most
/// kSmallFileLimit bytes (user_file.hpp), is a UserError too.
gait::GaitConfig readConfigFile(const std::string& path);
/// The configuration key that sets Ipopt option `name` ("solver.tolerance" for "tol", ...; such options
/// are refused in [solver.ipopt]), or "" for an option only [solver.ipopt] sets.
std::string keyOfIpoptOption(const std::string& name);
/// Validate a configuration built in code (the checks of parseConfigToml after reading).
void validateConfig(const gait::GaitConfig& config, const std::string& source);
/// The complete configuration as TOML (every key, with its value), which parses back to the same object.
std::string configToToml(const gait::GaitConfig& config);

/// One documented key of the file format.
struct ConfigKeyInfo {
  std::string path;  ///< e.g. "gait.stride"
  std::string type;  ///< number, integer, boolean, string, choice, table
  std::string default_value;
  std::string expected;  ///< range or choices, in words
  std::string doc;
};
std::vector<ConfigKeyInfo> configSchema();

}  // namespace crutchgait::run
