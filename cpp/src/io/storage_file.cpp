#include "crutchgait/io/storage_file.hpp"

#include <algorithm>
#include <sstream>

#include "crutchgait/user_file.hpp"

namespace crutchgait::io {

int StorageTable::column(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

namespace {

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(line);
  if (separator == ' ') {
    while (in >> item) out.push_back(item);
    return out;
  }
  while (std::getline(in, item, separator)) {
    item.erase(0, item.find_first_not_of(" \t\r"));
    item.erase(item.find_last_not_of(" \t\r") + 1);
    out.push_back(item);
  }
  return out;
}

std::string lineKey(int line_number) {
  return "line " + std::to_string(line_number);
}

/// The header line "inDegrees=yes|no".
bool inDegrees(const std::string& line, const std::string& path, int line_number) {
  const size_t eq = line.find('=');
  std::string value = eq == std::string::npos ? "" : line.substr(eq + 1);
  while (!value.empty() && (value.back() == '\r' || value.back() == ' ')) value.pop_back();
  if (value != "yes" && value != "no")
    throw UserError(path, lineKey(line_number), "'" + line + "'", "inDegrees=yes or inDegrees=no");
  return value == "yes";
}

/// One table value: all of `item` is the number ("nan" included: result tables write it where a phase
/// lacks a variable); "26.08abc" is no number.
double tableNumber(const std::string& item, const std::string& path, int line_number) {
  size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(item, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  const size_t end = item.find_last_not_of(" \r");
  if (used == 0 || end == std::string::npos || used != end + 1)
    throw UserError(path, lineKey(line_number), "'" + item + "'", "a number");
  return value;
}

}  // namespace

StorageTable readStorageFile(const std::string& path) {
  std::istringstream in(readUserFile(path, "table (.sto, .mot or .csv)", kTableFileLimit));
  const bool csv = path.size() > 4 && path.substr(path.size() - 4) == ".csv";
  StorageTable table;
  std::string line;
  int line_number = 0;
  if (!csv) {
    bool ended = false;
    while (std::getline(in, line)) {
      ++line_number;
      if (line.rfind("inDegrees", 0) == 0) table.in_degrees = inDegrees(line, path, line_number);
      if (line.rfind("endheader", 0) == 0) {
        ended = true;
        break;
      }
    }
    if (!ended) throw UserError::problem(path, "", "no 'endheader' line (not an OpenSim .sto/.mot file)");
  }
  const char separator = csv ? ',' : '\t';
  if (!std::getline(in, line)) throw UserError::problem(path, "", "no column names after the header");
  ++line_number;
  table.names = split(line, line.find(separator) == std::string::npos ? ' ' : separator);
  if (table.names.empty()) throw UserError::problem(path, lineKey(line_number), "no column names");
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> items =
        split(line, line.find(separator) == std::string::npos ? ' ' : separator);
    if (items.size() != table.names.size())
      throw UserError(path, lineKey(line_number), std::to_string(items.size()) + " values",
                      std::to_string(table.names.size()) + " (one per column)");
    std::vector<double> row;
    for (const std::string& item : items) row.push_back(tableNumber(item, path, line_number));
    rows.push_back(row);
  }
  if (rows.empty()) throw UserError::problem(path, "", "no data rows");
  table.values.resize(static_cast<int>(rows.size()), static_cast<int>(table.names.size()));
  for (size_t r = 0; r < rows.size(); ++r)
    for (size_t c = 0; c < rows[r].size(); ++c) table.values(r, c) = rows[r][c];
  for (int r = 1; r < table.values.rows(); ++r)
    if (!(table.values(r, 0) > table.values(r - 1, 0)))
      throw UserError::problem(path, "data row " + std::to_string(r + 1), "time is not strictly increasing");
  return table;
}

}  // namespace crutchgait::io
