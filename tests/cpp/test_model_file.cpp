// Model files: exact write -> read round trip, the shipped reference models equal what the builder makes
// today and load, and every kind of malformed or inconsistent file fails with a message that names the
// file, the entry and the problem.
//
// To regenerate models/ after a deliberate change of the builder:
//   CRUTCHGAIT_WRITE_REFERENCE_MODELS=1 build/<you>/test_model_file
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "crutchgait/io/model_file.hpp"
#include "crutchgait/io/reference_models.hpp"
#include "crutchgait/multibody/model.hpp"
#include "crutchgait/testing/random_model.hpp"

using namespace crutchgait;
using multibody::ModelSpec;

namespace {

bool sameSpec(const ModelSpec& a, const ModelSpec& b) {
  if (a.name != b.name || a.gravity != b.gravity || a.bodies.size() != b.bodies.size() ||
      a.joints.size() != b.joints.size() || a.points.size() != b.points.size())
    return false;
  for (size_t i = 0; i < a.bodies.size(); ++i) {
    const auto &x = a.bodies[i], &y = b.bodies[i];
    if (x.name != y.name || x.mass != y.mass || x.com != y.com || x.inertia != y.inertia) return false;
  }
  for (size_t i = 0; i < a.joints.size(); ++i) {
    const auto &x = a.joints[i], &y = b.joints[i];
    if (x.name != y.name || x.parent != y.parent || x.child != y.child ||
        x.location_in_parent != y.location_in_parent || x.orientation_in_parent != y.orientation_in_parent ||
        x.location_in_child != y.location_in_child || x.orientation_in_child != y.orientation_in_child ||
        x.steps.size() != y.steps.size())
      return false;
    for (size_t k = 0; k < x.steps.size(); ++k) {
      const auto &s = x.steps[k], &t = y.steps[k];
      if (s.type != t.type || s.axis != t.axis || s.coordinate != t.coordinate || s.value != t.value ||
          s.default_value != t.default_value || s.lower != t.lower || s.upper != t.upper)
        return false;
    }
  }
  for (size_t i = 0; i < a.points.size(); ++i) {
    const auto &x = a.points[i], &y = b.points[i];
    if (x.name != y.name || x.body != y.body || x.location != y.location || x.radius != y.radius)
      return false;
  }
  return true;
}

/// The file stores an inertia by its six independent entries, so only exactly symmetric inertias can
/// round-trip; the random test models are symmetric only to rounding (R D R^T).
ModelSpec symmetrized(ModelSpec spec) {
  for (auto& b : spec.bodies)
    b.inertia = (0.5 * (b.inertia + b.inertia.transpose())).eval();  // eval: no aliasing
  return spec;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A small valid model; the error tests break one thing in it at a time.
const std::string kValid = R"(
[model]
format_version = 1
name = "pendulum"

[[bodies]]
name = "link1"
mass = 1.5
com = [0.0, -0.2, 0.0]
inertia = [0.02, 0.001, 0.02, 0.0, 0.0, 0.0]

[[bodies]]
name = "link2"
mass = 1
com = [0, -0.2, 0]
inertia = [0.02, 0.001, 0.02, 0, 0, 0]

[[joints]]
name = "shoulder"
parent = "ground"
child = "link1"
steps = [
  { type = "rotation", axis = [0.0, 0.0, 1.0], coordinate = "q1", default = 0.0, range = [-3.0, 3.0] },
  { type = "rotation", axis = [1.0, 0.0, 0.0], locked = 0.1 },
]

[[joints]]
name = "elbow"
parent = "link1"
child = "link2"
location_in_parent = [0.0, -0.4, 0.0]
steps = [
  { type = "rotation", axis = [0.0, 0.0, 1.0], coordinate = "q2", range = [0.0, 2.5] },
]

[[points]]
name = "tip"
body = "link2"
location = [0.0, -0.4, 0.0]
radius = 0.02
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  REQUIRE_MESSAGE(at != std::string::npos, "test setup: '" << from << "' not in the base model");
  return text.replace(at, from.size(), to);
}

/// Parse `text` as file "bad.toml" and check the error names the file, the entry and the problem.
void checkError(const std::string& text, const std::string& entry, const std::string& problem) {
  try {
    io::parseModelToml(text, "bad.toml");
    FAIL("no error for a model that should fail with: " << entry << ": " << problem);
  } catch (const crutchgait::UserError& e) {
    const std::string message = e.what();
    INFO(message);
    CHECK(message.rfind("bad.toml: ", 0) == 0);
    CHECK(message.find(entry) != std::string::npos);
    CHECK(message.find(problem) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("the base model of the error tests is valid") {
  const ModelSpec spec = io::parseModelToml(kValid, "valid.toml");
  const multibody::Model model(spec);
  CHECK(model.nq() == 2);
  CHECK(spec.joints[0].steps[1].coordinate.empty());
  CHECK(spec.joints[0].steps[1].value == 0.1);
  CHECK(spec.joints[1].steps[0].default_value == 0.0);
  CHECK(spec.bodies[1].mass == 1.0);  // integers are accepted for numbers
  CHECK(spec.points[0].radius == 0.02);
}

TEST_CASE("write -> read round trip is exact") {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const ModelSpec spec = symmetrized(testing::randomModelSpec(seed, 9));
    CHECK(sameSpec(io::parseModelToml(io::modelToToml(spec), "random.toml"), spec));
  }
  for (const io::ReferenceModel& m : io::referenceModels()) {
    INFO(m.file_name);
    const std::string text = io::modelToToml(m.spec);
    CHECK(sameSpec(io::parseModelToml(text, m.file_name), m.spec));
    CHECK(io::modelToToml(io::parseModelToml(text, m.file_name)) == text);
  }
  // Through a file, with awkward names and numbers.
  ModelSpec spec = symmetrized(testing::randomModelSpec(9, 4));
  spec.name = "quote\" back\\slash";
  spec.bodies[0].mass = 1e-300;
  spec.bodies[1].com = Eigen::Vector3d(-0.0, 1.0 / 3.0, 12345678901234567.0);
  const std::string path = "model_file_roundtrip_test.toml";
  io::writeModelFile(spec, path);
  CHECK(sameSpec(io::readModelFile(path), spec));
  CHECK(std::signbit(io::readModelFile(path).bodies[1].com.x()));
  std::remove(path.c_str());
}

TEST_CASE("the shipped model files are what the builder makes today, and they load") {
  const std::string directory = CRUTCHGAIT_MODELS_DIR;
  if (std::getenv("CRUTCHGAIT_WRITE_REFERENCE_MODELS")) io::writeReferenceModels(directory);
  const std::vector<io::ReferenceModel> models = io::referenceModels();
  CHECK(models.size() == 6);
  for (const io::ReferenceModel& m : models) {
    const std::string path = directory + "/" + m.file_name;
    INFO(path);
    const std::string shipped = readText(path);
    REQUIRE_MESSAGE(!shipped.empty(), "missing; regenerate with CRUTCHGAIT_WRITE_REFERENCE_MODELS=1");
    CHECK_MESSAGE(shipped == io::modelToToml(m.spec),
                  "out of date; regenerate with CRUTCHGAIT_WRITE_REFERENCE_MODELS=1 test_model_file");
    const ModelSpec loaded = io::readModelFile(path);
    CHECK(sameSpec(loaded, m.spec));
    const multibody::Model model(loaded);
    CHECK(model.nq() == (m.file_name.find("_2d") != std::string::npos     ? 16
                         : m.file_name.find("_2.5d") != std::string::npos ? 24
                                                                          : 33));
  }
}

TEST_CASE("error: TOML syntax") {
  checkError(replaced(kValid, "mass = 1.5", "mass = = 1.5"), "TOML syntax (line 8", "");
}

TEST_CASE("error: missing field") {
  checkError(replaced(kValid, "mass = 1.5\n", ""), "body 'link1'", "missing required key 'mass'");
  checkError(replaced(kValid, "name = \"link1\"\n", ""), "bodies[0]", "missing required key 'name'");
  checkError(replaced(kValid, "child = \"link2\"\n", ""), "joint 'elbow'", "missing required key 'child'");
  checkError(replaced(kValid, ", range = [0.0, 2.5]", ""), "joint 'elbow' step 1 (coordinate 'q2')",
             "missing required key 'range'");
  checkError(replaced(kValid, "format_version = 1\n", ""), "[model]",
             "missing required key 'format_version'");
  checkError(replaced(kValid, ", locked = 0.1", ""), "joint 'shoulder' step 2",
             "missing required key 'coordinate' (or 'locked' for a locked step)");
}

TEST_CASE("error: wrong type") {
  checkError(replaced(kValid, "mass = 1.5", "mass = \"heavy\""), "body 'link1'",
             "'mass': expected a number, found a string (line 8)");
  checkError(replaced(kValid, "com = [0.0, -0.2, 0.0]", "com = [0.0, -0.2]"), "body 'link1'",
             "'com': expected an array of 3 numbers, found an array of 2 elements");
  checkError(replaced(kValid, "parent = \"ground\"", "parent = 0"), "joint 'shoulder'",
             "'parent': expected a string, found an integer");
  checkError(replaced(kValid, "type = \"rotation\", axis = [1.0, 0.0, 0.0]",
                      "type = \"twist\", axis = [1.0, 0.0, 0.0]"),
             "joint 'shoulder' step 2", "'type': 'twist' is not a motion type");
}

TEST_CASE("error: unknown key, with the closest key suggested") {
  checkError(replaced(kValid, "mass = 1.5", "masss = 1.5"), "body 'link1'",
             "unknown key 'masss' (did you mean 'mass'?)");
  checkError(
      replaced(kValid, "location_in_parent = [0.0, -0.4, 0.0]", "location_in_parnet = [0.0, -0.4, 0.0]"),
      "joint 'elbow'", "unknown key 'location_in_parnet' (did you mean 'location_in_parent'?)");
  checkError(replaced(kValid, "[[points]]", "[[point]]"), "top level",
             "unknown key 'point' (did you mean 'points'?)");
  checkError(replaced(kValid, "locked = 0.1", "locked = 0.1, range = [0.0, 1.0]"), "joint 'shoulder' step 2",
             "unknown key 'range'");
}

TEST_CASE("error: negative mass") {
  checkError(replaced(kValid, "mass = 1.5", "mass = -1.5"), "body 'link1'",
             "mass -1.5 must be >= 0 (line 6)");
}

TEST_CASE("error: non-positive-definite inertia") {
  checkError(replaced(kValid, "inertia = [0.02, 0.001, 0.02, 0.0, 0.0, 0.0]",
                      "inertia = [0.02, -0.001, 0.02, 0.0, 0.0, 0.0]"),
             "body 'link1'", "inertia is not positive definite");
  checkError(replaced(kValid, "inertia = [0.02, 0.001, 0.02, 0.0, 0.0, 0.0]",
                      "inertia = [0.02, 0.001, 0.02, 0.5, 0.0, 0.0]"),
             "body 'link1'", "inertia is not positive definite");
  checkError(replaced(kValid, "inertia = [0.02, 0.001, 0.02, 0.0, 0.0, 0.0]",
                      "inertia = [0.001, 0.001, 0.02, 0.0, 0.0, 0.0]"),
             "body 'link1'", "triangle inequality");
}

TEST_CASE("error: unknown parent body, with the closest body suggested") {
  checkError(replaced(kValid, "parent = \"link1\"", "parent = \"lnk1\""), "joint 'elbow'",
             "unknown parent body 'lnk1' (did you mean 'link1'?)");
  checkError(replaced(kValid, "body = \"link2\"", "body = \"hand\""), "point 'tip'", "unknown body 'hand'");
}

TEST_CASE("error: duplicate coordinate name") {
  checkError(replaced(kValid, "coordinate = \"q2\"", "coordinate = \"q1\""), "joint 'elbow'",
             "duplicate coordinate name 'q1'");
}

TEST_CASE("error: range with lower > upper, default outside the range") {
  checkError(replaced(kValid, "range = [0.0, 2.5]", "range = [2.5, 0.0]"), "joint 'elbow'",
             "coordinate 'q2': range lower 2.5 > upper 0");
  checkError(replaced(kValid, "default = 0.0, range = [-3.0, 3.0]", "default = 4.0, range = [-3.0, 3.0]"),
             "joint 'shoulder'", "default 4 outside range [-3, 3]");
}

TEST_CASE("error: other inconsistencies") {
  checkError(replaced(kValid, "name = \"link2\"", "name = \"link1\""), "body 'link1'", "duplicate body name");
  checkError(
      replaced(kValid, "parent = \"link1\"\nchild = \"link2\"", "parent = \"ground\"\nchild = \"link1\""),
      "joint 'elbow'", "body 'link1' already has a joint");
  checkError(replaced(kValid, "locked = 0.1", "locked = 0.1, coordinate = \"q3\""), "joint 'shoulder' step 2",
             "has both 'coordinate' and 'locked'");
  checkError(replaced(kValid, "format_version = 1", "format_version = 2"), "[model]",
             "'format_version': 2.0 is not supported");
  checkError(replaced(kValid, "axis = [0.0, 0.0, 1.0], coordinate = \"q2\"",
                      "axis = [0.0, 0.0, 0.0], coordinate = \"q2\""),
             "joint 'elbow'", "axis must be a non-zero vector");
  try {
    io::readModelFile("no/such/model.toml");
    FAIL("no error for a missing file");
  } catch (const crutchgait::UserError& e) {
    CHECK(std::string(e.what()) == "no/such/model.toml: cannot read the model file (no such file)");
    CHECK(e.file() == "no/such/model.toml");
  }
}
