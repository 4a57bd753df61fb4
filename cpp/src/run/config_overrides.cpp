#include "crutchgait/run/config_overrides.hpp"

#include <toml++/toml.h>

#include <sstream>

#include "crutchgait/run/config_file.hpp"
#include "crutchgait/user_error.hpp"
#include "toml_merge.hpp"

namespace crutchgait::run {

namespace {

constexpr const char* kSource = "--set";

/// One assignment as a TOML table ({solver = {max_iterations = 5}}), checked as a configuration.
toml::table assignmentTable(const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw UserError(kSource, "", "'" + assignment + "'", "key=value (e.g. --set solver.max_iterations=50)");
  const std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  const std::string text = key + " = " + value;
  toml::table table;
  try {
    table = toml::parse(text);
  } catch (const toml::parse_error&) {
    throw UserError(kSource, key, "'" + value + "'",
                    "a TOML value: a number, true/false, or a string in quotes (" + key + "='\"text\"')");
  }
  return table;
}

/// Whether an error about configuration key `error_key` is about the assignment of `key` (the key, a table
/// holding it, or a key inside it).
bool concerns(const std::string& error_key, const std::string& key) {
  const auto within = [](const std::string& inner, const std::string& outer) {
    return inner == outer || inner.rfind(outer + ".", 0) == 0;
  };
  return !error_key.empty() && (within(error_key, key) || within(key, error_key));
}

/// The merged configuration checked: a mistake about an assigned key is said of --set, any other of `source`.
void checkMerged(const std::string& text, const std::string& source, const std::vector<std::string>& keys) {
  try {
    parseConfigToml(text, source);
  } catch (const UserError& e) {
    for (const std::string& key : keys) {
      if (!concerns(e.key(), key)) continue;
      const std::string prefix = (e.file().empty() ? "" : e.file() + ": ") + e.key() + ": ";
      const std::string message = e.what();
      throw UserError::problem(kSource, e.key(),
                               message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message);
    }
    throw;
  }
}

}  // namespace

std::string withOverrides(const std::string& toml, const std::vector<std::string>& assignments,
                          const std::string& source) {
  if (assignments.empty()) return toml;
  toml::table merged = toml::parse(toml, source);
  std::vector<std::string> keys;
  for (const std::string& a : assignments) {
    const toml::table assignment = assignmentTable(a);
    if (assignment.at_path("patient.file") ||
        (assignment.contains("patient") && !assignment["patient"].is_table()))
      throw UserError::problem(kSource, "patient.file",
                               "a patient file is read with the configuration file that names it; set "
                               "patient.file there, or --set the patient's keys themselves");
    mergeTomlInto(merged, assignment);
    keys.push_back(a.substr(0, a.find('=')));
  }
  std::ostringstream out;
  out << merged;
  checkMerged(out.str(), source, keys);
  return out.str();
}

}  // namespace crutchgait::run
