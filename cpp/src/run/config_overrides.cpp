#include "crutchgait/run/config_overrides.hpp"

#include <toml++/toml.h>

#include <sstream>

#include "crutchgait/run/config_file.hpp"
#include "crutchgait/user_error.hpp"

namespace crutchgait::run {

namespace {

constexpr const char* kSource = "--set";

/// `from`'s keys set into `into`: tables merged key by key, any other value replaced.
void mergeInto(toml::table& into, const toml::table& from) {
  for (const auto& [key, node] : from) {
    toml::table* inner = into[key].as_table();
    if (inner && node.is_table())
      mergeInto(*inner, *node.as_table());
    else
      into.insert_or_assign(key, node);
  }
}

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
  parseConfigToml(text, kSource);  // the key exists and takes such a value
  return table;
}

}  // namespace

std::string withOverrides(const std::string& toml, const std::vector<std::string>& assignments) {
  if (assignments.empty()) return toml;
  std::vector<toml::table> tables;
  for (const std::string& a : assignments) tables.push_back(assignmentTable(a));
  toml::table merged = toml::parse(toml);
  for (const toml::table& t : tables) mergeInto(merged, t);
  std::ostringstream out;
  out << merged;
  return out.str();
}

}  // namespace crutchgait::run
