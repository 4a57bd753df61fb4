#include "crutchgait/io/nlp_iterate_file.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <vector>

#include "crutchgait/io/xml_text.hpp"
#include "crutchgait/user_error.hpp"
#include "crutchgait/user_file.hpp"

namespace crutchgait::io {
namespace {

constexpr const char* kHeader = "kind,name,s,value,lambda,z_L,z_U";
constexpr int kFields = 7;

/// A number, or "" for NaN (an entry without a node).
std::string optionalNumber(double v) {
  return std::isnan(v) ? std::string() : detail::number(v);
}

void writeEntry(std::ostringstream& out, const char* kind, const std::string& name, double s, double value,
                const std::string& multipliers) {
  out << kind << ',' << detail::csvField(name) << ',' << optionalNumber(s) << ',' << detail::number(value)
      << ',' << multipliers << '\n';
}

/// The fields of one CSV line (RFC 4180 quoting; no line breaks inside fields).
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (in_quotes && ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (ch == '"') {
      in_quotes = !in_quotes;
    } else if (ch == ',' && !in_quotes) {
      fields.emplace_back();
    } else if (ch != '\r' || in_quotes) {
      fields.back() += ch;
    }
  }
  return fields;
}

class EntryReader {
 public:
  EntryReader(const std::string& path, int line, std::vector<std::string> fields)
      : path_(path), line_(line), fields_(std::move(fields)) {}

  const std::string& text(int column) const { return fields_[column]; }
  /// A number in `column`; `empty_allowed` gives NaN for an empty field.
  double number(int column, bool empty_allowed = false) const {
    const std::string& t = fields_[column];
    if (t.empty() && empty_allowed) return std::numeric_limits<double>::quiet_NaN();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || end != t.c_str() + t.size() || errno == ERANGE)
      throw error(column, "'" + t + "'", empty_allowed ? "a number or nothing" : "a number");
    return v;
  }
  /// An empty field (a column the entry's kind does not have).
  void requireEmpty(int column, const std::string& why) const {
    if (!fields_[column].empty()) throw error(column, "'" + fields_[column] + "'", "nothing (" + why + ")");
  }
  UserError error(int column, const std::string& value, const std::string& expected) const {
    static const char* names[kFields] = {"kind", "name", "s", "value", "lambda", "z_L", "z_U"};
    return UserError(path_, "line " + std::to_string(line_) + ", column " + names[column], value, expected);
  }

 private:
  const std::string& path_;
  int line_;
  std::vector<std::string> fields_;
};

struct Columns {
  std::vector<double> s, value, first, second;
};

Eigen::VectorXd vector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

}  // namespace

std::string nlpIterateCsv(const nlp::NlpIterate& it) {
  it.checkSizes();
  std::ostringstream out;
  out << kHeader << '\n';
  for (int i = 0; i < it.variableCount(); ++i)
    writeEntry(out, "variable", it.variable_names[i], it.variable_times[i], it.x[i],
               "," + detail::number(it.lower_bound_multipliers[i]) + "," +
                   detail::number(it.upper_bound_multipliers[i]));
  for (int i = 0; i < it.constraintCount(); ++i)
    writeEntry(out, "constraint", it.constraint_names[i], it.constraint_times[i], it.g[i],
               detail::number(it.constraint_multipliers[i]) + ",,");
  return out.str();
}

nlp::NlpIterate readNlpIterateFile(const std::string& path) {
  std::istringstream in(readUserFile(path, "NLP iterate file", kTableFileLimit));
  std::string line;
  if (!std::getline(in, line) || csvFields(line) != csvFields(kHeader))
    throw UserError(path, "line 1", "'" + line + "'", std::string("the header '") + kHeader + "'");
  nlp::NlpIterate it;
  Columns variables, constraints;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::vector<std::string> fields = csvFields(line);
    if (static_cast<int>(fields.size()) != kFields)
      throw UserError(path, "line " + std::to_string(number), std::to_string(fields.size()) + " fields",
                      std::to_string(kFields) + " (" + kHeader + ")");
    const EntryReader e(path, number, std::move(fields));
    const bool variable = e.text(0) == "variable";
    if (!variable && e.text(0) != "constraint")
      throw e.error(0, "'" + e.text(0) + "'", "'variable' or 'constraint'");
    if (variable && !constraints.s.empty())
      throw e.error(0, "'variable'", "every variable before the first constraint");
    if (e.text(1).empty()) throw e.error(1, "''", "the entry's name");
    Columns& c = variable ? variables : constraints;
    (variable ? it.variable_names : it.constraint_names).push_back(e.text(1));
    c.s.push_back(e.number(2, true));
    c.value.push_back(e.number(3));
    if (variable) {
      e.requireEmpty(4, "a variable has no constraint multiplier");
      c.first.push_back(e.number(5));
      c.second.push_back(e.number(6));
    } else {
      c.first.push_back(e.number(4));
      e.requireEmpty(5, "a constraint has no bound multipliers");
      e.requireEmpty(6, "a constraint has no bound multipliers");
    }
  }
  it.variable_times = vector(variables.s);
  it.x = vector(variables.value);
  it.lower_bound_multipliers = vector(variables.first);
  it.upper_bound_multipliers = vector(variables.second);
  it.constraint_times = vector(constraints.s);
  it.g = vector(constraints.value);
  it.constraint_multipliers = vector(constraints.first);
  return it;
}

}  // namespace crutchgait::io
