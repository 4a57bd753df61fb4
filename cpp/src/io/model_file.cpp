#include "crutchgait/io/model_file.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "crutchgait/io/closest_name.hpp"
#include "crutchgait/user_file.hpp"

namespace crutchgait::io {

using multibody::BodySpec;
using multibody::JointSpec;
using multibody::JointStepSpec;
using multibody::Mat3;
using multibody::ModelSpec;
using multibody::MotionType;
using multibody::PointSpec;
using multibody::Vec3;

namespace {

constexpr int kFormatVersion = 1;

// ---- messages ------------------------------------------------------------------------------------

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

/// " (did you mean 'x'?)" for the closest candidate within a few edits, else "; expected one of ...".
std::string suggestion(const std::string& given, const std::vector<std::string>& candidates) {
  if (const auto best = closestName(given, candidates)) return " (did you mean " + quoted(*best) + "?)";
  if (candidates.size() > 12) return "";
  std::string all;
  for (const std::string& c : candidates) all += (all.empty() ? "" : ", ") + quoted(c);
  return "; expected one of " + all;
}

std::string typeName(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date/time";
  }
}

std::string lineOf(const toml::node& node) {
  const auto& begin = node.source().begin;
  return begin.line > 0 ? " (line " + std::to_string(begin.line) + ")" : "";
}

// ---- reading -------------------------------------------------------------------------------------

/// Reads one TOML table as a model entry: typed access to its keys with errors that name the file, the
/// entry and the key; every key must be known and every key read once.
class Entry {
 public:
  Entry(const std::string& file, std::string name, const toml::table& table)
      : file_(file), name_(std::move(name)), table_(table) {}

  const std::string& name() const { return name_; }
  void rename(std::string name) { name_ = std::move(name); }

  [[noreturn]] void fail(const std::string& problem, const toml::node* at = nullptr) const {
    throw UserError::problem(file_, name_, problem + lineOf(at ? *at : table_));
  }

  /// Reject keys other than `allowed`, suggesting the closest one.
  void checkKeys(const std::vector<std::string>& allowed) const {
    for (const auto& [key, value] : table_) {
      const std::string k(key.str());
      if (std::find(allowed.begin(), allowed.end(), k) == allowed.end())
        fail("unknown key " + quoted(k) + suggestion(k, allowed), &value);
    }
  }

  bool has(const std::string& key) const { return table_.contains(key); }

  const toml::node& require(const std::string& key) const {
    const toml::node* node = table_.get(key);
    if (!node) fail("missing required key " + quoted(key));
    return *node;
  }

  std::string string(const std::string& key) const {
    const toml::node& node = require(key);
    if (!node.is_string()) fail(quoted(key) + ": expected a string, found " + typeName(node), &node);
    return std::string(*node.value<std::string>());
  }

  double number(const std::string& key) const { return toNumber(key, require(key)); }
  double number(const std::string& key, double fallback) const { return has(key) ? number(key) : fallback; }

  Vec3 vector3(const std::string& key) const {
    const std::vector<double> v = numbers(key, 3);
    return Vec3(v[0], v[1], v[2]);
  }
  Vec3 vector3(const std::string& key, const Vec3& fallback) const {
    return has(key) ? vector3(key) : fallback;
  }

  std::vector<double> numbers(const std::string& key, size_t count) const {
    const toml::node& node = require(key);
    const toml::array* array = node.as_array();
    if (!array || array->size() != count)
      fail(quoted(key) + ": expected an array of " + std::to_string(count) + " numbers, found " +
               (array ? "an array of " + std::to_string(array->size()) + " elements" : typeName(node)),
           &node);
    std::vector<double> out;
    for (size_t i = 0; i < count; ++i)
      out.push_back(toNumber(key + "[" + std::to_string(i) + "]", (*array)[i]));
    return out;
  }

  /// The tables of an array of tables (absent key = empty).
  std::vector<const toml::table*> tables(const std::string& key) const {
    std::vector<const toml::table*> out;
    if (!has(key)) return out;
    const toml::node& node = require(key);
    const toml::array* array = node.as_array();
    if (!array) fail(quoted(key) + ": expected an array of tables, found " + typeName(node), &node);
    for (size_t i = 0; i < array->size(); ++i) {
      const toml::table* t = (*array)[i].as_table();
      if (!t)
        fail(quoted(key) + "[" + std::to_string(i) + "]: expected a table, found " + typeName((*array)[i]),
             &(*array)[i]);
      out.push_back(t);
    }
    return out;
  }

 private:
  double toNumber(const std::string& key, const toml::node& node) const {
    if (const auto* f = node.as_floating_point()) return f->get();
    if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
    fail(quoted(key) + ": expected a number, found " + typeName(node), &node);
  }

  const std::string& file_;
  std::string name_;
  const toml::table& table_;
};

const std::vector<std::string> kTopKeys = {"model", "bodies", "joints", "points"};
const std::vector<std::string> kModelKeys = {"format_version", "name", "gravity"};
const std::vector<std::string> kBodyKeys = {"name", "mass", "com", "inertia"};
const std::vector<std::string> kJointKeys = {"name",
                                             "parent",
                                             "child",
                                             "location_in_parent",
                                             "orientation_in_parent",
                                             "location_in_child",
                                             "orientation_in_child",
                                             "steps"};
const std::vector<std::string> kCoordinateStepKeys = {"type", "axis", "coordinate", "default", "range"};
const std::vector<std::string> kLockedStepKeys = {"type", "axis", "locked"};
const std::vector<std::string> kPointKeys = {"name", "body", "location", "radius"};

/// "body 'pelvis'" once the name is known, "bodies[3]" before.
std::string entryName(const char* kind, const char* array, size_t index, const toml::table& table) {
  const toml::node* name = table.get("name");
  if (name && name->is_string())
    return std::string(kind) + " " + quoted(std::string(*name->value<std::string>()));
  return std::string(array) + "[" + std::to_string(index) + "]";
}

BodySpec readBody(const std::string& file, size_t index, const toml::table& table) {
  Entry e(file, entryName("body", "bodies", index, table), table);
  e.checkKeys(kBodyKeys);
  BodySpec b;
  b.name = e.string("name");
  b.mass = e.number("mass");
  b.com = e.vector3("com");
  const std::vector<double> i = e.numbers("inertia", 6);  // Ixx Iyy Izz Ixy Ixz Iyz
  b.inertia << i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2];
  return b;
}

JointStepSpec readStep(const std::string& file, const std::string& joint, size_t index,
                       const toml::table& table) {
  Entry e(file, joint + " step " + std::to_string(index + 1), table);
  JointStepSpec s;
  const std::string type = e.string("type");
  if (type == "rotation")
    s.type = MotionType::Rotation;
  else if (type == "translation")
    s.type = MotionType::Translation;
  else
    e.fail("'type': " + quoted(type) + " is not a motion type" +
           suggestion(type, {"rotation", "translation"}));
  s.axis = e.vector3("axis");
  const bool coordinate = e.has("coordinate"), locked = e.has("locked");
  if (coordinate == locked)
    e.fail(coordinate ? "has both 'coordinate' and 'locked'; a step is either driven or locked"
                      : "missing required key 'coordinate' (or 'locked' for a locked step)");
  if (locked) {
    e.checkKeys(kLockedStepKeys);
    s.value = e.number("locked");
    return s;
  }
  e.checkKeys(kCoordinateStepKeys);
  s.coordinate = e.string("coordinate");
  if (s.coordinate.empty()) e.fail("'coordinate': the name is empty");
  e.rename(joint + " step " + std::to_string(index + 1) + " (coordinate " + quoted(s.coordinate) + ")");
  const std::vector<double> range = e.numbers("range", 2);
  s.lower = range[0];
  s.upper = range[1];
  s.default_value = e.number("default", 0.0);
  return s;
}

JointSpec readJoint(const std::string& file, size_t index, const toml::table& table) {
  Entry e(file, entryName("joint", "joints", index, table), table);
  e.checkKeys(kJointKeys);
  JointSpec j;
  j.name = e.string("name");
  j.parent = e.string("parent");
  j.child = e.string("child");
  j.location_in_parent = e.vector3("location_in_parent", Vec3::Zero());
  j.orientation_in_parent = e.vector3("orientation_in_parent", Vec3::Zero());
  j.location_in_child = e.vector3("location_in_child", Vec3::Zero());
  j.orientation_in_child = e.vector3("orientation_in_child", Vec3::Zero());
  const std::vector<const toml::table*> steps = e.tables("steps");
  for (size_t k = 0; k < steps.size(); ++k) j.steps.push_back(readStep(file, e.name(), k, *steps[k]));
  return j;
}

PointSpec readPoint(const std::string& file, size_t index, const toml::table& table) {
  Entry e(file, entryName("point", "points", index, table), table);
  e.checkKeys(kPointKeys);
  PointSpec p;
  p.name = e.string("name");
  p.body = e.string("body");
  p.location = e.vector3("location");
  p.radius = e.number("radius", 0.0);
  return p;
}

/// Body references with a suggestion of the closest body name (before multibody validation, which would
/// report them without one).
void checkBodyReferences(const std::string& file, const ModelSpec& spec,
                         const std::map<std::string, std::string>& lines) {
  std::vector<std::string> names;
  for (const BodySpec& b : spec.bodies) names.push_back(b.name);
  auto known = [&](const std::string& n) { return std::find(names.begin(), names.end(), n) != names.end(); };
  auto line = [&](const std::string& entry) {
    const auto it = lines.find(entry);
    return it == lines.end() ? std::string() : it->second;
  };
  for (const JointSpec& j : spec.joints) {
    const std::string entry = "joint " + quoted(j.name);
    std::vector<std::string> parents = names;
    parents.push_back("ground");
    if (j.parent != "ground" && !known(j.parent))
      throw UserError::problem(
          file, entry,
          "unknown parent body " + quoted(j.parent) + suggestion(j.parent, parents) + line(entry));
    if (!known(j.child))
      throw UserError::problem(
          file, entry, "unknown child body " + quoted(j.child) + suggestion(j.child, names) + line(entry));
  }
  for (const PointSpec& p : spec.points) {
    const std::string entry = "point " + quoted(p.name);
    if (!known(p.body))
      throw UserError::problem(file, entry,
                               "unknown body " + quoted(p.body) + suggestion(p.body, names) + line(entry));
  }
}

/// The line of each named entry ("body 'pelvis'" -> " (line 12)"), to locate multibody validation errors.
void recordLine(std::map<std::string, std::string>& lines, const std::string& entry,
                const toml::table& table) {
  lines.emplace(entry, lineOf(table));
}

std::string lineForMessage(const std::map<std::string, std::string>& lines, const std::string& message) {
  std::string best, line;
  for (const auto& [entry, l] : lines)
    if (message.compare(0, entry.size(), entry) == 0 && message.size() > entry.size() &&
        message[entry.size()] == ':' && entry.size() > best.size()) {
      best = entry;
      line = l;
    }
  return line;
}

// ---- writing -------------------------------------------------------------------------------------

/// Shortest text that reads back to exactly `x`, always recognisable as a TOML float.
std::string tomlNumber(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[40];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
  std::string s(buffer, end);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

std::string tomlVector(const Vec3& v) {
  return "[" + tomlNumber(v[0]) + ", " + tomlNumber(v[1]) + ", " + tomlNumber(v[2]) + "]";
}

std::string tomlString(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char hex[8];
          std::snprintf(hex, sizeof hex, "\\u%04x", c);
          out += hex;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string degrees(double radians) {
  std::ostringstream s;
  s.precision(6);
  s << radians * 180.0 / 3.14159265358979323846;
  return s.str();
}

void writeStep(std::ostringstream& out, const JointStepSpec& s) {
  const bool rotation = s.type == MotionType::Rotation;
  out << "  { type = " << (rotation ? "\"rotation\"" : "\"translation\"")
      << ", axis = " << tomlVector(s.axis);
  if (s.coordinate.empty()) {
    out << ", locked = " << tomlNumber(s.value) << " },";
    if (rotation && s.value != 0.0) out << "  # " << degrees(s.value) << " deg";
    out << "\n";
    return;
  }
  out << ", coordinate = " << tomlString(s.coordinate) << ", default = " << tomlNumber(s.default_value)
      << ", range = [" << tomlNumber(s.lower) << ", " << tomlNumber(s.upper) << "] },";
  if (rotation) out << "  # [" << degrees(s.lower) << ", " << degrees(s.upper) << "] deg";
  out << "\n";
}

}  // namespace

ModelSpec parseModelToml(const std::string& text, const std::string& source_name) {
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& at = e.source().begin;
    throw UserError::problem(source_name, "",
                             "TOML syntax (line " + std::to_string(at.line) + ", column " +
                                 std::to_string(at.column) + "): " + std::string(e.description()));
  }
  Entry top(source_name, "top level", root);
  top.checkKeys(kTopKeys);

  ModelSpec spec;
  std::map<std::string, std::string> lines;
  const toml::node& model_node = top.require("model");
  const toml::table* model_table = model_node.as_table();
  if (!model_table) top.fail("'model': expected a table, found " + typeName(model_node), &model_node);
  Entry model(source_name, "[model]", *model_table);
  model.checkKeys(kModelKeys);
  const double version = model.number("format_version");
  if (version != kFormatVersion)
    model.fail("'format_version': " + tomlNumber(version) + " is not supported; this reader reads version " +
                   std::to_string(kFormatVersion),
               model_table->get("format_version"));
  spec.name = model.string("name");
  spec.gravity = model.vector3("gravity", spec.gravity);
  lines.emplace("model " + quoted(spec.name), lineOf(*model_table));

  const std::vector<const toml::table*> bodies = top.tables("bodies");
  if (bodies.empty()) top.fail("missing required key 'bodies' (a model needs at least one [[bodies]] entry)");
  for (size_t i = 0; i < bodies.size(); ++i) {
    spec.bodies.push_back(readBody(source_name, i, *bodies[i]));
    const std::string entry = "body " + quoted(spec.bodies.back().name);
    if (lines.count(entry))  // before the reference checks, which would otherwise report a symptom
      throw UserError::problem(source_name, entry, "duplicate body name" + lineOf(*bodies[i]));
    recordLine(lines, entry, *bodies[i]);
  }
  const std::vector<const toml::table*> joints = top.tables("joints");
  for (size_t i = 0; i < joints.size(); ++i) {
    spec.joints.push_back(readJoint(source_name, i, *joints[i]));
    recordLine(lines, "joint " + quoted(spec.joints.back().name), *joints[i]);
  }
  const std::vector<const toml::table*> points = top.tables("points");
  for (size_t i = 0; i < points.size(); ++i) {
    spec.points.push_back(readPoint(source_name, i, *points[i]));
    recordLine(lines, "point " + quoted(spec.points.back().name), *points[i]);
  }

  checkBodyReferences(source_name, spec, lines);
  try {
    const multibody::Model validated(spec);
  } catch (const multibody::ModelError& e) {
    const std::string message = e.what();
    throw UserError::problem(source_name, "", message + lineForMessage(lines, message));
  }
  return spec;
}

ModelSpec readModelFile(const std::string& path) {
  return parseModelToml(readUserFile(path, "model file", kSmallFileLimit), path);
}

std::string modelToToml(const ModelSpec& spec) {
  std::ostringstream out;
  out << "# crutchgait model file, format version " << kFormatVersion << " (see docs/model_format.md).\n"
      << "# Units: m, kg, kg m^2, rad. World frame: x forward, y up, z right (OpenSim); gravity along -y.\n"
      << "# Body frames: com and inertia (about the com, body axes, [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]).\n"
      << "# Joints: the child body moves relative to the parent through `steps`, elementary rotations and\n"
      << "# translations applied in order, each about `axis` in the frame reached so far; a step either has "
         "a\n"
      << "# coordinate (name, default, range) or is locked at a constant value. No steps = a weld.\n"
      << "# Orientations are body-fixed X-Y-Z Euler angles [rad].\n\n";
  out << "[model]\nformat_version = " << kFormatVersion << "\nname = " << tomlString(spec.name)
      << "\ngravity = " << tomlVector(spec.gravity) << "\n";

  out << "\n# ---- bodies " << std::string(86, '-') << "\n";
  for (const BodySpec& b : spec.bodies) {
    const Mat3& i = b.inertia;
    out << "\n[[bodies]]\nname = " << tomlString(b.name) << "\nmass = " << tomlNumber(b.mass)
        << "\ncom = " << tomlVector(b.com) << "\ninertia = [" << tomlNumber(i(0, 0)) << ", "
        << tomlNumber(i(1, 1)) << ", " << tomlNumber(i(2, 2)) << ", " << tomlNumber(i(0, 1)) << ", "
        << tomlNumber(i(0, 2)) << ", " << tomlNumber(i(1, 2)) << "]\n";
  }

  out << "\n# ---- joints " << std::string(86, '-') << "\n";
  for (const JointSpec& j : spec.joints) {
    out << "\n[[joints]]\nname = " << tomlString(j.name) << "\nparent = " << tomlString(j.parent)
        << "\nchild = " << tomlString(j.child)
        << "\nlocation_in_parent = " << tomlVector(j.location_in_parent)
        << "\norientation_in_parent = " << tomlVector(j.orientation_in_parent)
        << "\nlocation_in_child = " << tomlVector(j.location_in_child)
        << "\norientation_in_child = " << tomlVector(j.orientation_in_child) << "\n";
    if (j.steps.empty()) {
      out << "steps = []  # weld\n";
      continue;
    }
    out << "steps = [\n";
    for (const JointStepSpec& s : j.steps) writeStep(out, s);
    out << "]\n";
  }

  out << "\n# ---- points (contact spheres: radius > 0; markers: radius 0) " << std::string(37, '-') << "\n";
  for (const PointSpec& p : spec.points)
    out << "\n[[points]]\nname = " << tomlString(p.name) << "\nbody = " << tomlString(p.body)
        << "\nlocation = " << tomlVector(p.location) << "\nradius = " << tomlNumber(p.radius) << "\n";
  return out.str();
}

void writeModelFile(const ModelSpec& spec, const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw UserError::problem(path, "file", "cannot be opened for writing");
  out << modelToToml(spec);
  if (!out) throw UserError::problem(path, "file", "writing failed");
}

}  // namespace crutchgait::io
