// The TOML problem file: one validator, used by the C++ program and by Python alike. Every mistake is
// reported before any solving, naming the file, the key path and what was expected.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "crutchgait/gait/config.hpp"

namespace crutchgait::run {

/// A configuration mistake. what() reads "<file>: <key>: <problem>".
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, std::string key, const std::string& problem);
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  std::string key_;
};

/// Parse and validate TOML text; `source` names it in errors (a file path, or e.g. "<python>").
gait::GaitConfig parseConfigToml(const std::string& text, const std::string& source);
/// Read and validate a file; a missing or unreadable file is a ConfigError too.
gait::GaitConfig readConfigFile(const std::string& path);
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
