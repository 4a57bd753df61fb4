#include "crutchgait/io/xml_text.hpp"

#include <cmath>
#include <fstream>
#include <locale>
#include <sstream>
#include <stdexcept>

namespace crutchgait::io::detail {

std::string number(double value) {
  if (value == 0.0) return "0";  // also folds -0
  std::ostringstream s;
  s.imbue(std::locale::classic());
  // The shortest precision that round-trips keeps files readable (0.5, not 0.50000000000000000).
  for (int digits = 15; digits <= 17; ++digits) {
    s.str("");
    s.precision(digits);
    s << value;
    if (std::stod(s.str()) == value) break;
  }
  return s.str();
}

std::string vector3(const Eigen::Vector3d& v) {
  return number(v.x()) + " " + number(v.y()) + " " + number(v.z());
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char ch : text) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::string xmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string UniqueNames::make(const std::string& base) {
  std::string name = base;
  for (int k = 2; !taken_.insert(name).second; ++k) name = base + "_" + std::to_string(k);
  return name;
}

void writeTextFile(const std::string& text, const std::string& path, const std::string& what) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot open '" + path + "' for writing the " + what);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("writing the " + what + " to '" + path + "' failed");
}

}  // namespace crutchgait::io::detail
