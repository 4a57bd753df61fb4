// A minimal XML reader for the exporter tests: elements, attributes and text; comments, the declaration and
// processing instructions are skipped. Throws std::runtime_error on malformed input (unbalanced or
// mismatched tags, unterminated constructs), which is what "well-formed" means in these tests.
#pragma once

#include <Eigen/Core>
#include <cstdlib>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace crutchgait::testing {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;  ///< concatenated character data directly inside this element
  std::vector<std::unique_ptr<XmlElement>> children;

  /// Children with this name (direct children only).
  std::vector<const XmlElement*> all(const std::string& child) const {
    std::vector<const XmlElement*> out;
    for (const auto& c : children)
      if (c->name == child) out.push_back(c.get());
    return out;
  }
  /// The single child with this name; throws if there is none.
  const XmlElement& one(const std::string& child) const {
    for (const auto& c : children)
      if (c->name == child) return *c;
    throw std::runtime_error("element <" + name + "> has no child <" + child + ">");
  }
  bool has(const std::string& child) const { return !all(child).empty(); }
  const std::string& attribute(const std::string& key) const {
    auto it = attributes.find(key);
    if (it == attributes.end()) throw std::runtime_error("element <" + name + "> has no attribute " + key);
    return it->second;
  }
  /// Every descendant (any depth) with this name.
  void collect(const std::string& descendant, std::vector<const XmlElement*>& out) const {
    for (const auto& c : children) {
      if (c->name == descendant) out.push_back(c.get());
      c->collect(descendant, out);
    }
  }
};

/// Whitespace-separated numbers of a text.
inline std::vector<double> numbers(const std::string& text) {
  std::istringstream s(text);
  std::vector<double> out;
  for (std::string token; s >> token;) out.push_back(std::strtod(token.c_str(), nullptr));
  return out;
}

inline Eigen::Vector3d vector3(const std::string& text) {
  const std::vector<double> v = numbers(text);
  if (v.size() != 3) throw std::runtime_error("expected 3 numbers, got '" + text + "'");
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

class XmlReader {
 public:
  static std::unique_ptr<XmlElement> parse(const std::string& text) {
    XmlReader r(text);
    r.skipProlog();
    auto root = r.element();
    r.skipMisc();
    if (r.pos_ != text.size()) throw std::runtime_error("content after the root element");
    return root;
  }

 private:
  explicit XmlReader(const std::string& text) : s_(text) {}

  void skipSpace() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool startsWith(const char* token) const {
    return s_.compare(pos_, std::char_traits<char>::length(token), token) == 0;
  }
  void skipPast(const char* token) {
    const size_t end = s_.find(token, pos_);
    if (end == std::string::npos)
      throw std::runtime_error(std::string("unterminated construct, missing ") + token);
    pos_ = end + std::char_traits<char>::length(token);
  }
  void skipMisc() {
    for (;;) {
      skipSpace();
      if (startsWith("<!--"))
        skipPast("-->");
      else if (startsWith("<?"))
        skipPast("?>");
      else
        return;
    }
  }
  void skipProlog() { skipMisc(); }

  std::string name() {
    const size_t start = pos_;
    while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_' ||
                                s_[pos_] == '-' || s_[pos_] == ':' || s_[pos_] == '.'))
      ++pos_;
    if (pos_ == start) throw std::runtime_error("expected a name at offset " + std::to_string(pos_));
    return s_.substr(start, pos_ - start);
  }

  static std::string unescape(const std::string& t) {
    std::string out;
    for (size_t i = 0; i < t.size(); ++i) {
      if (t[i] != '&') {
        out += t[i];
        continue;
      }
      const size_t end = t.find(';', i);
      if (end == std::string::npos) throw std::runtime_error("unterminated entity");
      const std::string entity = t.substr(i + 1, end - i - 1);
      static const std::map<std::string, char> known{
          {"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}};
      auto it = known.find(entity);
      if (it == known.end()) throw std::runtime_error("unknown entity &" + entity + ";");
      out += it->second;
      i = end;
    }
    return out;
  }

  std::unique_ptr<XmlElement> element() {
    if (pos_ >= s_.size() || s_[pos_] != '<')
      throw std::runtime_error("expected '<' at offset " + std::to_string(pos_));
    ++pos_;
    auto e = std::make_unique<XmlElement>();
    e->name = name();
    for (;;) {
      skipSpace();
      if (startsWith("/>")) {
        pos_ += 2;
        return e;
      }
      if (startsWith(">")) {
        ++pos_;
        break;
      }
      const std::string key = name();
      skipSpace();
      if (!startsWith("=")) throw std::runtime_error("attribute " + key + " without value");
      ++pos_;
      skipSpace();
      const char quote = s_[pos_];
      if (quote != '"' && quote != '\'') throw std::runtime_error("unquoted attribute " + key);
      const size_t end = s_.find(quote, pos_ + 1);
      if (end == std::string::npos) throw std::runtime_error("unterminated attribute " + key);
      if (!e->attributes.emplace(key, unescape(s_.substr(pos_ + 1, end - pos_ - 1))).second)
        throw std::runtime_error("duplicate attribute " + key + " in <" + e->name + ">");
      pos_ = end + 1;
    }
    for (;;) {
      if (pos_ >= s_.size()) throw std::runtime_error("unterminated element <" + e->name + ">");
      if (startsWith("<!--")) {
        skipPast("-->");
      } else if (startsWith("</")) {
        pos_ += 2;
        const std::string closing = name();
        if (closing != e->name) throw std::runtime_error("<" + e->name + "> closed by </" + closing + ">");
        skipSpace();
        if (!startsWith(">")) throw std::runtime_error("malformed closing tag </" + closing);
        ++pos_;
        return e;
      } else if (startsWith("<")) {
        e->children.push_back(element());
      } else {
        const size_t end = s_.find('<', pos_);
        if (end == std::string::npos) throw std::runtime_error("unterminated element <" + e->name + ">");
        e->text += unescape(s_.substr(pos_, end - pos_));
        pos_ = end;
      }
    }
  }

  const std::string& s_;
  size_t pos_ = 0;
};

}  // namespace crutchgait::testing
