// Internal helpers for reading biomechanical parameter files with toml++: every failure becomes a
// UserError naming the file, the dotted key, the value found and what was expected.
#pragma once

#include <toml++/toml.h>

#include <cmath>
#include <set>
#include <sstream>
#include <string>

#include "crutchgait/biomech/parameter_file.hpp"
#include "crutchgait/user_file.hpp"

namespace crutchgait::biomech::detail {

inline toml::table parseTomlFile(const std::string& path) {
  const std::string text = readUserFile(path, "parameter file", kSmallFileLimit);
  try {
    return toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << "TOML syntax error at line " << e.source().begin.line << ", column " << e.source().begin.column
        << ": " << e.description();
    throw UserError::problem(path, "", msg.str());
  }
}

inline std::string describeNode(const toml::node& node) {
  std::ostringstream out;
  if (node.is_string()) {
    out << '"' << node.value_or(std::string()) << '"';
  } else if (node.is_table()) {
    out << "a table";
  } else if (node.is_array()) {
    out << "an array";
  } else if (node.is_boolean()) {
    out << (node.value_or(false) ? "true" : "false");
  } else if (node.is_integer()) {
    out << node.value_or(int64_t(0));
  } else if (node.is_floating_point()) {
    out << node.value_or(0.0);
  } else {
    out << "a value";
  }
  return out.str();
}

/// Reads typed entries of one table; keys are reported as `prefix.key`.
class TableReader {
 public:
  TableReader(const std::string& path, std::string prefix, const toml::table& table)
      : path_(path), prefix_(std::move(prefix)), table_(table) {}

  std::string key(const std::string& k) const { return prefix_.empty() ? k : prefix_ + "." + k; }

  [[noreturn]] void fail(const std::string& k, const std::string& found, const std::string& expected) const {
    throw UserError(path_, key(k), found, expected);
  }
  [[noreturn]] void missing(const std::string& k, const std::string& expected) const {
    throw UserError::problem(path_, key(k), "missing (expected " + expected + ")");
  }

  bool has(const std::string& k) const { return table_.contains(k); }

  double number(const std::string& k) const {
    const toml::node* node = table_.get(k);
    if (!node) missing(k, "a number");
    return asNumber(k, *node);
  }
  double number(const std::string& k, double fallback) const {
    const toml::node* node = table_.get(k);
    return node ? asNumber(k, *node) : fallback;
  }
  double positive(const std::string& k) const {
    const double v = number(k);
    if (!(v > 0.0)) fail(k, describeNode(*table_.get(k)), "a positive number");
    return v;
  }
  double positive(const std::string& k, double fallback) const {
    if (!has(k)) return fallback;
    return positive(k);
  }
  int sign(const std::string& k) const {
    const toml::node* node = table_.get(k);
    if (!node) missing(k, "+1 or -1");
    const double v = asNumber(k, *node);
    if (v != 1.0 && v != -1.0) fail(k, describeNode(*node), "+1 or -1");
    return static_cast<int>(v);
  }
  std::string string(const std::string& k) const {
    const toml::node* node = table_.get(k);
    if (!node) missing(k, "a string");
    if (!node->is_string()) fail(k, describeNode(*node), "a string");
    return node->value_or(std::string());
  }
  std::string string(const std::string& k, const std::string& fallback) const {
    return has(k) ? string(k) : fallback;
  }
  const toml::table& table(const std::string& k) const {
    const toml::node* node = table_.get(k);
    if (!node) missing(k, "a table");
    if (!node->is_table()) fail(k, describeNode(*node), "a table");
    return *node->as_table();
  }

  /// Every key must be one of `allowed` (plus `extra_tables`, sub-tables of any name when allow_tables).
  void rejectUnknownKeys(const std::set<std::string>& allowed, bool allow_tables = false) const {
    for (const auto& [k, node] : table_) {
      const std::string name(k.str());
      if (allowed.count(name) || (allow_tables && node.is_table())) continue;
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(name, describeNode(node), "no such key; known keys: " + list);
    }
  }

  const toml::table& raw() const { return table_; }
  const std::string& path() const { return path_; }
  const std::string& prefix() const { return prefix_; }

 private:
  double asNumber(const std::string& k, const toml::node& node) const {
    if (!node.is_number()) fail(k, describeNode(node), "a number");
    const double v = node.value_or(0.0);
    if (!std::isfinite(v)) fail(k, describeNode(node), "a finite number");
    return v;
  }

  std::string path_;
  std::string prefix_;
  const toml::table& table_;
};

}  // namespace crutchgait::biomech::detail
