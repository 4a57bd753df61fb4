// URDF and OpenSim exporters: the documents are well formed, their element counts match the model, and a
// model rebuilt from each document by that format's own semantics (URDF: one motion per joint after the
// joint origin; OpenSim CustomJoint: translations along parent-frame axes, then body-fixed rotations) has
// the same inverse dynamics as the original at random states. Pinocchio's reading of the URDF is checked
// in tests/python/test_pinocchio.py.
#include <doctest/doctest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "crutchgait/biomech/human_model.hpp"
#include "crutchgait/io/osim_export.hpp"
#include "crutchgait/io/urdf_export.hpp"
#include "crutchgait/multibody.hpp"
#include "crutchgait/testing/random_model.hpp"
#include "xml_reader.hpp"

using namespace crutchgait::multibody;
using crutchgait::io::ExportError;
using crutchgait::testing::numbers;
using crutchgait::testing::randomModelSpec;
using crutchgait::testing::vector3;
using crutchgait::testing::XmlElement;
using crutchgait::testing::XmlReader;

using crutchgait::testing::randomVector;

namespace {

/// A random tree with named points (one with a radius) whose joints all fit an OpenSim CustomJoint:
/// translations moved (stably) ahead of rotations.
ModelSpec exportableSpec(unsigned seed, int bodies) {
  ModelSpec spec = randomModelSpec(seed, bodies);
  for (JointSpec& j : spec.joints)
    std::stable_partition(j.steps.begin(), j.steps.end(),
                          [](const JointStepSpec& s) { return s.type == MotionType::Translation; });
  spec.points.push_back(PointSpec{"tip", spec.bodies.back().name, Vec3(0.1, -0.2, 0.05), 0.02});
  spec.points.push_back(PointSpec{"marker", spec.bodies.front().name, Vec3(-0.05, 0.1, 0.0), 0.0});
  return spec;
}

/// Largest relative difference of inverse dynamics between two models with the same coordinate names,
/// over random states (coordinates mapped by name).
double inverseDynamicsMismatch(const Model& a, const Model& b, unsigned seed, int states = 20) {
  REQUIRE(a.nq() == b.nq());
  std::vector<int> map(a.nq());
  for (int i = 0; i < a.nq(); ++i) map[i] = b.coordinateIndex(a.coordinates()[i].name);
  Data<double> da(a), db(b);
  std::mt19937 rng(seed);
  double worst = 0.0;
  for (int k = 0; k < states; ++k) {
    const Eigen::VectorXd q = randomVector(rng, a.nq()), qd = randomVector(rng, a.nq()),
                          qdd = randomVector(rng, a.nq());
    Eigen::VectorXd qb(a.nq()), qdb(a.nq()), qddb(a.nq());
    for (int i = 0; i < a.nq(); ++i) qb[map[i]] = q[i], qdb[map[i]] = qd[i], qddb[map[i]] = qdd[i];
    const Eigen::VectorXd ta = inverseDynamics<double>(a, da, q, qd, qdd);
    const Eigen::VectorXd tb = inverseDynamics<double>(b, db, qb, qdb, qddb);
    Eigen::VectorXd tb_in_a(a.nq());
    for (int i = 0; i < a.nq(); ++i) tb_in_a[i] = tb[map[i]];
    worst = std::max(worst, (ta - tb_in_a).norm() / (1.0 + ta.norm()));
  }
  return worst;
}

double clampedZero(double lower, double upper) {
  return std::clamp(0.0, lower, upper);
}

// ---------------------------------------------------------------------------------------------- URDF

Mat3 rpyMatrix(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

/// URDF semantics as a ModelSpec: each link a body (massless without <inertial>), each joint one step
/// after its origin; the root link "ground" is the world.
ModelSpec specFromUrdf(const XmlElement& robot) {
  ModelSpec spec;
  spec.name = robot.attribute("name");
  for (const XmlElement* link : robot.all("link")) {
    if (link->attribute("name") == "ground") continue;
    BodySpec b;
    b.name = link->attribute("name");
    if (link->has("inertial")) {
      const XmlElement& in = link->one("inertial");
      REQUIRE(vector3(in.one("origin").attribute("rpy")).isZero());
      b.com = vector3(in.one("origin").attribute("xyz"));
      b.mass = std::stod(in.one("mass").attribute("value"));
      const XmlElement& i = in.one("inertia");
      auto at = [&](const char* key) { return std::stod(i.attribute(key)); };
      b.inertia << at("ixx"), at("ixy"), at("ixz"), at("ixy"), at("iyy"), at("iyz"), at("ixz"), at("iyz"),
          at("izz");
    }
    spec.bodies.push_back(b);
  }
  for (const XmlElement* joint : robot.all("joint")) {
    JointSpec j;
    j.name = joint->attribute("name");
    j.parent = joint->one("parent").attribute("link");
    j.child = joint->one("child").attribute("link");
    const XmlElement& origin = joint->one("origin");
    j.location_in_parent = vector3(origin.attribute("xyz"));
    j.orientation_in_parent = eulerXYZ(rpyMatrix(vector3(origin.attribute("rpy"))));
    const std::string type = joint->attribute("type");
    if (type != "fixed") {
      JointStepSpec s;
      s.type = type == "revolute" ? MotionType::Rotation : MotionType::Translation;
      s.axis = vector3(joint->one("axis").attribute("xyz"));
      s.coordinate = j.name;
      s.lower = std::stod(joint->one("limit").attribute("lower"));
      s.upper = std::stod(joint->one("limit").attribute("upper"));
      s.default_value = clampedZero(s.lower, s.upper);
      j.steps.push_back(s);
    }
    spec.joints.push_back(j);
  }
  spec.gravity = Vec3(0.0, -9.80665, 0.0);
  return spec;
}

// --------------------------------------------------------------------------------------------- OpenSim

/// OpenSim semantics as a ModelSpec: offset frames become the joint frames; a CustomJoint's translations
/// (along parent-frame axes) come first, then its rotations (each about an axis of the rotated frame).
ModelSpec specFromOsim(const XmlElement& document) {
  const XmlElement& model = document.one("Model");
  ModelSpec spec;
  spec.name = model.attribute("name");
  spec.gravity = vector3(model.one("gravity").text);
  for (const XmlElement* body : model.one("BodySet").one("objects").all("Body")) {
    BodySpec b;
    b.name = body->attribute("name");
    b.mass = std::stod(body->one("mass").text);
    b.com = vector3(body->one("mass_center").text);
    const std::vector<double> i = numbers(body->one("inertia").text);
    REQUIRE(i.size() == 6);
    b.inertia << i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2];
    spec.bodies.push_back(b);
  }
  for (const auto& joint : model.one("JointSet").one("objects").children) {
    JointSpec j;
    j.name = joint->attribute("name");
    std::map<std::string, const XmlElement*> frames;
    for (const XmlElement* f : joint->one("frames").all("PhysicalOffsetFrame"))
      frames[f->attribute("name")] = f;
    const XmlElement& parent = *frames.at(joint->one("socket_parent_frame").text);
    const XmlElement& child = *frames.at(joint->one("socket_child_frame").text);
    const std::string parent_path = parent.one("socket_parent").text;
    j.parent = parent_path == "/ground" ? "ground" : parent_path.substr(std::string("/bodyset/").size());
    j.child = child.one("socket_parent").text.substr(std::string("/bodyset/").size());
    j.location_in_parent = vector3(parent.one("translation").text);
    j.orientation_in_parent = vector3(parent.one("orientation").text);
    j.location_in_child = vector3(child.one("translation").text);
    j.orientation_in_child = vector3(child.one("orientation").text);
    if (joint->name == "CustomJoint") {
      std::map<std::string, const XmlElement*> coordinates;
      for (const XmlElement* c : joint->one("coordinates").all("Coordinate"))
        coordinates[c->attribute("name")] = c;
      std::map<std::string, const XmlElement*> axes;
      for (const XmlElement* a : joint->one("SpatialTransform").all("TransformAxis"))
        axes[a->attribute("name")] = a;
      for (const char* name :
           {"translation1", "translation2", "translation3", "rotation1", "rotation2", "rotation3"}) {
        const XmlElement& a = *axes.at(name);
        JointStepSpec s;
        s.type = name[0] == 'r' ? MotionType::Rotation : MotionType::Translation;
        s.axis = vector3(a.one("axis").text);
        s.coordinate = a.one("coordinates").text;
        if (s.coordinate.empty()) {
          s.value = std::stod(a.one("Constant").one("value").text);
        } else {
          REQUIRE(numbers(a.one("LinearFunction").one("coefficients").text) == std::vector<double>{1.0, 0.0});
          const XmlElement& c = *coordinates.at(s.coordinate);
          const std::vector<double> range = numbers(c.one("range").text);
          s.lower = range.at(0);
          s.upper = range.at(1);
          s.default_value = std::stod(c.one("default_value").text);
        }
        j.steps.push_back(s);
      }
    } else {
      REQUIRE(joint->name == "WeldJoint");
    }
    spec.joints.push_back(j);
  }
  return spec;
}

}  // namespace

TEST_CASE("URDF: well formed, one joint per link named after its coordinate, limits from the ranges") {
  const Model model(exportableSpec(3, 10));
  const std::string urdf = crutchgait::io::modelToUrdf(model);
  const auto robot = XmlReader::parse(urdf);
  CHECK(robot->name == "robot");
  const auto links = robot->all("link");
  const auto joints = robot->all("joint");
  const int n_points = static_cast<int>(model.points().size());
  CHECK(links.size() == size_t(1 + model.numLinks() + model.numBodies() + n_points));
  CHECK(joints.size() == links.size() - 1);  // a tree rooted at "ground"

  std::set<std::string> moving;
  for (const XmlElement* j : joints) {
    const std::string type = j->attribute("type");
    if (type == "fixed") continue;
    const std::string name = j->attribute("name");
    REQUIRE(model.hasCoordinate(name));
    const Coordinate& c = model.coordinates()[model.coordinateIndex(name)];
    CHECK(type == (c.type == MotionType::Rotation ? "revolute" : "prismatic"));
    CHECK(std::stod(j->one("limit").attribute("lower")) == c.lower);
    CHECK(std::stod(j->one("limit").attribute("upper")) == c.upper);
    CHECK(vector3(j->one("axis").attribute("xyz")).norm() == doctest::Approx(1.0).epsilon(1e-15));
    moving.insert(name);
  }
  CHECK(moving.size() == size_t(model.nq()));

  double mass = 0.0;
  int inertials = 0;
  for (const XmlElement* l : links)
    if (l->has("inertial")) ++inertials, mass += std::stod(l->one("inertial").one("mass").attribute("value"));
  CHECK(inertials == model.numBodies());
  CHECK(mass == doctest::Approx(model.totalMass()).epsilon(1e-15));
}

TEST_CASE("URDF: a model rebuilt from the document has the same inverse dynamics") {
  for (unsigned seed : {1u, 2u, 5u, 8u}) {
    CAPTURE(seed);
    const Model model(randomModelSpec(seed, 12));  // any step sequence: URDF has one link per motion
    const Model rebuilt(specFromUrdf(*XmlReader::parse(crutchgait::io::modelToUrdf(model))));
    CHECK(rebuilt.totalMass() == doctest::Approx(model.totalMass()).epsilon(1e-14));
    CHECK(inverseDynamicsMismatch(model, rebuilt, seed) < 1e-12);
  }
}

TEST_CASE("OpenSim: well formed, bodies, joints, coordinates and markers match the model") {
  const Model model(exportableSpec(4, 10));
  const auto document = XmlReader::parse(crutchgait::io::modelToOsim(model));
  CHECK(document->name == "OpenSimDocument");
  CHECK(document->attribute("Version") == "40000");
  const XmlElement& m = document->one("Model");
  CHECK(vector3(m.one("gravity").text) == model.gravity());
  CHECK(m.has("Ground"));
  CHECK(m.one("BodySet").one("objects").all("Body").size() == size_t(model.numBodies()));
  const auto& joints = m.one("JointSet").one("objects").children;
  CHECK(joints.size() == model.joints().size());

  std::set<std::string> coordinates;
  int custom = 0, weld = 0;
  for (const auto& j : joints) {
    const JointSpec& spec = model.joints()[model.jointIndex(j->attribute("name"))];
    const bool has_coordinate = std::any_of(spec.steps.begin(), spec.steps.end(),
                                            [](const JointStepSpec& s) { return !s.coordinate.empty(); });
    CHECK(j->name == (has_coordinate ? "CustomJoint" : "WeldJoint"));
    CHECK(j->one("frames").all("PhysicalOffsetFrame").size() == 2);
    if (j->name == "WeldJoint") {
      ++weld;
      continue;
    }
    ++custom;
    const auto axes = j->one("SpatialTransform").all("TransformAxis");
    REQUIRE(axes.size() == 6);
    const char* names[] = {"rotation1",    "rotation2",    "rotation3",
                           "translation1", "translation2", "translation3"};
    std::multiset<std::string> driven;
    for (int k = 0; k < 6; ++k) {
      CHECK(axes[k]->attribute("name") == names[k]);
      if (!axes[k]->one("coordinates").text.empty()) driven.insert(axes[k]->one("coordinates").text);
    }
    for (const XmlElement* c : j->one("coordinates").all("Coordinate")) {
      const std::string name = c->attribute("name");
      CHECK(driven.count(name) == 1);  // every coordinate drives exactly one transform axis
      const Coordinate& mc = model.coordinates()[model.coordinateIndex(name)];
      CHECK(numbers(c->one("range").text) == std::vector<double>{mc.lower, mc.upper});
      CHECK(std::stod(c->one("default_value").text) == mc.default_value);
      coordinates.insert(name);
    }
    CHECK(driven.size() == j->one("coordinates").all("Coordinate").size());
  }
  CHECK(coordinates.size() == size_t(model.nq()));
  CHECK(custom + weld == static_cast<int>(joints.size()));
  CHECK(weld > 0);
  const auto markers = m.one("MarkerSet").one("objects").all("Marker");
  REQUIRE(markers.size() == model.points().size());
  CHECK(markers[0]->one("socket_parent_frame").text == "/bodyset/" + model.points()[0].body);
  CHECK(m.one("ContactGeometrySet").one("objects").all("ContactSphere").size() == 1);
}

TEST_CASE("OpenSim: a model rebuilt with CustomJoint semantics has the same inverse dynamics") {
  for (unsigned seed : {1u, 2u, 5u, 8u}) {
    CAPTURE(seed);
    const Model model(exportableSpec(seed, 12));
    const Model rebuilt(specFromOsim(*XmlReader::parse(crutchgait::io::modelToOsim(model))));
    CHECK(inverseDynamicsMismatch(model, rebuilt, seed) < 1e-12);
  }
}

TEST_CASE("human models: URDF and OpenSim documents rebuild to the same inverse dynamics") {
  using namespace crutchgait::biomech;
  for (const std::string& subject : referenceSubjectNames()) {
    for (const Dimension dimension : {Dimension::D2, Dimension::D2_5, Dimension::D3}) {
      CAPTURE(subject);
      CAPTURE(dimensionName(dimension));
      const Model model(buildHumanModelSpec(referenceSubject(subject), dimension));
      const Model from_urdf(specFromUrdf(*XmlReader::parse(crutchgait::io::modelToUrdf(model))));
      CHECK(inverseDynamicsMismatch(model, from_urdf, 3) < 1e-12);
      const auto osim = XmlReader::parse(crutchgait::io::modelToOsim(model));
      CHECK(osim->one("Model").one("MarkerSet").one("objects").all("Marker").size() == model.points().size());
      const Model from_osim(specFromOsim(*osim));
      CHECK(inverseDynamicsMismatch(model, from_osim, 4) < 1e-12);
    }
  }
}

TEST_CASE("OpenSim: locked steps around and between the driven steps are kept") {
  ModelSpec spec = exportableSpec(6, 3);
  JointSpec& j = spec.joints[1];
  auto locked = [](MotionType type, Vec3 axis, double value) {
    JointStepSpec s;
    s.type = type;
    s.axis = axis;
    s.value = value;
    return s;
  };
  auto driven = [](MotionType type, Vec3 axis, const std::string& name) {
    JointStepSpec s;
    s.type = type;
    s.axis = axis;
    s.coordinate = name;
    return s;
  };
  // locked lead-in, a translation after a locked rotation (which also takes a rotation slot), locked tail
  j.steps = {locked(MotionType::Rotation, Vec3(0.3, 1, 0), 0.4),
             locked(MotionType::Translation, Vec3::UnitX(), 0.1),
             driven(MotionType::Translation, Vec3(0, 1, 0.2), "t1"),
             locked(MotionType::Rotation, Vec3(1, 0, 1), -0.7),
             driven(MotionType::Translation, Vec3::UnitZ(), "t2"),
             driven(MotionType::Rotation, Vec3::UnitZ(), "r1"),
             driven(MotionType::Rotation, Vec3(0, 1, 1), "r2"),
             locked(MotionType::Translation, Vec3(1, 1, 0), 0.05),
             locked(MotionType::Rotation, Vec3::UnitY(), 1.1)};
  // a locked rotation between driven rotations, and a locked translation between driven translations
  spec.joints[2].steps = {driven(MotionType::Translation, Vec3(1, 0, 0.3), "u1"),
                          locked(MotionType::Translation, Vec3::UnitY(), -0.2),
                          driven(MotionType::Translation, Vec3::UnitZ(), "u2"),
                          driven(MotionType::Rotation, Vec3(1, 2, 0), "s1"),
                          locked(MotionType::Rotation, Vec3::UnitX(), 0.25),
                          driven(MotionType::Rotation, Vec3(0, 1, 1), "s2")};
  const Model model(spec);
  const Model rebuilt(specFromOsim(*XmlReader::parse(crutchgait::io::modelToOsim(model))));
  CHECK(inverseDynamicsMismatch(model, rebuilt, 6) < 1e-12);
}

TEST_CASE("OpenSim: a step sequence without a CustomJoint equivalent fails naming the joint") {
  ModelSpec spec = exportableSpec(7, 3);
  JointSpec& j = spec.joints[2];
  j.steps.clear();
  JointStepSpec r;
  r.coordinate = "spin";
  JointStepSpec t;
  t.type = MotionType::Translation;
  t.coordinate = "slide";
  j.steps = {r, t};  // a translation along an axis that turns with the rotation
  try {
    (void)crutchgait::io::modelToOsim(Model(spec));
    FAIL("expected ExportError");
  } catch (const ExportError& e) {
    CHECK(std::string(e.what()).find("joint '" + j.name + "'") != std::string::npos);
    CHECK(std::string(e.what()).find("step 2") != std::string::npos);
  }
  j.steps.assign(4, r);
  for (int k = 0; k < 4; ++k) j.steps[k].coordinate = "spin" + std::to_string(k);
  const std::string expected = "joint '" + j.name + "': needs 4 rotations";
  CHECK_THROWS_WITH_AS((void)crutchgait::io::modelToOsim(Model(spec)), doctest::Contains(expected.c_str()),
                       ExportError);
}

TEST_CASE("OpenSim: a CoordinateActuator per given actuator, its optimal force exact; bad actuators fail") {
  const Model model(exportableSpec(8, 4));
  const std::string coordinate = model.coordinates()[1].name;
  const double force = 123.456789012345;
  const auto document = XmlReader::parse(crutchgait::io::modelToOsim(model, {{coordinate, force}}));
  const auto actuators = document->one("Model").one("ForceSet").one("objects").all("CoordinateActuator");
  REQUIRE(actuators.size() == 1);
  CHECK(actuators[0]->attribute("name") == coordinate + "_actuator");
  CHECK(actuators[0]->one("coordinate").text == coordinate);
  CHECK(std::stod(actuators[0]->one("optimal_force").text) == force);
  CHECK(XmlReader::parse(crutchgait::io::modelToOsim(model))
            ->one("Model")
            .one("ForceSet")
            .one("objects")
            .all("CoordinateActuator")
            .empty());
  CHECK_THROWS_WITH_AS((void)crutchgait::io::modelToOsim(model, {{"no_such", 1.0}}),
                       doctest::Contains("'no_such', which is no coordinate"), std::invalid_argument);
  CHECK_THROWS_WITH_AS((void)crutchgait::io::modelToOsim(model, {{coordinate, 0.0}}),
                       doctest::Contains("optimal force 0, expected a positive number"),
                       std::invalid_argument);
}

TEST_CASE("OpenSim state paths name the joint that drives the coordinate") {
  const Model model(exportableSpec(8, 4));
  for (const JointSpec& joint : model.joints())
    for (const JointStepSpec& step : joint.steps)
      if (!step.coordinate.empty())
        CHECK(crutchgait::io::osimStatePath(model, step.coordinate, "speed") ==
              "/jointset/" + joint.name + "/" + step.coordinate + "/speed");
  CHECK_THROWS_AS((void)crutchgait::io::osimStatePath(model, "no_such", "value"), std::invalid_argument);
}

TEST_CASE("write functions store the document and name an unwritable path") {
  const Model model(exportableSpec(9, 4));
  const std::string path = "/tmp/crutchgait_test_export_" + std::to_string(::getpid());
  for (int format = 0; format < 2; ++format) {
    const std::string file = path + (format == 0 ? ".urdf" : ".osim");
    if (format == 0)
      crutchgait::io::writeUrdf(model, file);
    else
      crutchgait::io::writeOsim(model, file);
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    CHECK(text.str() ==
          (format == 0 ? crutchgait::io::modelToUrdf(model) : crutchgait::io::modelToOsim(model)));
    std::remove(file.c_str());
  }
  CHECK_THROWS_WITH(crutchgait::io::writeUrdf(model, "/nonexistent-dir/m.urdf"),
                    doctest::Contains("/nonexistent-dir/m.urdf"));
  CHECK_THROWS_WITH(crutchgait::io::writeOsim(model, "/nonexistent-dir/m.osim"),
                    doctest::Contains("/nonexistent-dir/m.osim"));
}
