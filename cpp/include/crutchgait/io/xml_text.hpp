// Text helpers of the file writers (model exporters, result folder): lossless number text, CSV and XML
// escaping, unique names, file output.
#pragma once

#include <Eigen/Core>
#include <set>
#include <string>

namespace crutchgait::io::detail {

/// Shortest text that reads back to the same double (17 significant digits at most), locale-independent.
std::string number(double value);

/// "x y z" with number() for each component.
std::string vector3(const Eigen::Vector3d& v);

/// A CSV field: `text` as it is, or in double quotes (inner quotes doubled) when it holds a comma, a quote
/// or a line break (RFC 4180).
std::string csvField(const std::string& text);

/// Text safe inside an XML attribute value or element.
std::string xmlEscape(const std::string& text);

/// Hands out names that are unique within one namespace: `base` if free, else base_2, base_3, ...
class UniqueNames {
 public:
  /// Claim `name` exactly; returns false if it was already taken.
  bool reserve(const std::string& name) { return taken_.insert(name).second; }
  std::string make(const std::string& base);

 private:
  std::set<std::string> taken_;
};

/// Write `text` to `path`; throws std::runtime_error naming the path and the `what` of the file on failure.
void writeTextFile(const std::string& text, const std::string& path, const std::string& what);

}  // namespace crutchgait::io::detail
