#include "crutchgait/multibody/model.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

namespace crutchgait::multibody {

namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void fail(const std::string& message) {
  throw ModelError(message);
}

void validateInertia(const BodySpec& body) {
  const std::string where = "body '" + body.name + "': ";
  if (!std::isfinite(body.mass) || body.mass < 0.0) fail(where + "mass " + fmt(body.mass) + " must be >= 0");
  if (!body.com.allFinite()) fail(where + "com is not finite");
  if (!body.inertia.allFinite()) fail(where + "inertia is not finite");
  if ((body.inertia - body.inertia.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1.0 + body.inertia.norm()))
    fail(where + "inertia is not symmetric");
  if (body.mass == 0.0 && body.inertia.isZero(0.0)) return;
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(body.inertia);
  const Vec3 p = eig.eigenvalues();
  if (p.minCoeff() <= 0.0)
    fail(where + "inertia is not positive definite (smallest principal moment " + fmt(p.minCoeff()) + ")");
  const double tol = 1e-9 * p.maxCoeff();
  if (p[0] + p[1] < p[2] - tol || p[0] + p[2] < p[1] - tol || p[1] + p[2] < p[0] - tol)
    fail(where + "principal moments violate the triangle inequality (not a physical inertia)");
  if (body.mass == 0.0) fail(where + "mass is 0 but the inertia is not");
}

/// Add a rigid body (mass, com and inertia about the com, all in link axes) to a link's inertia.
void addInertia(Link& link, double mass, const Vec3& com, const Mat3& inertia) {
  const double total = link.mass + mass;
  if (total == 0.0) return;
  const Vec3 c = (link.mass * link.com + mass * com) / total;
  auto shift = [&c](double m, const Vec3& at) {
    const Vec3 d = at - c;
    return Mat3(m * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()));
  };
  link.inertia = link.inertia + shift(link.mass, link.com) + inertia + shift(mass, com);
  link.com = c;
  link.mass = total;
}

}  // namespace

Mat3 rotationXYZ(const Vec3& a) {
  return (Eigen::AngleAxisd(a.x(), Vec3::UnitX()) * Eigen::AngleAxisd(a.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(a.z(), Vec3::UnitZ()))
      .toRotationMatrix();
}

Vec3 eulerXYZ(const Mat3& r) {
  // R = Rx(a) Ry(b) Rz(c): r(0,2) = sin b.
  const double b = std::asin(std::clamp(r(0, 2), -1.0, 1.0));
  const double a = std::atan2(-r(1, 2), r(2, 2));
  const double c = std::atan2(-r(0, 1), r(0, 0));
  return Vec3(a, b, c);
}

Model::Model(ModelSpec spec) : spec_(std::move(spec)) {
  validate();
  compile();
}

void Model::validate() const {
  if (spec_.bodies.empty()) fail("model '" + spec_.name + "': has no bodies");
  if (!spec_.gravity.allFinite()) fail("model '" + spec_.name + "': gravity is not finite");
  std::set<std::string> bodies;
  for (const BodySpec& b : spec_.bodies) {
    if (b.name.empty()) fail("a body has an empty name");
    if (b.name == "ground") fail("body 'ground': the name is reserved for the world frame");
    if (!bodies.insert(b.name).second) fail("body '" + b.name + "': duplicate body name");
    validateInertia(b);
  }
  std::set<std::string> joints, coordinates;
  std::map<std::string, std::string> parent_of;
  for (const JointSpec& j : spec_.joints) {
    const std::string where = "joint '" + j.name + "': ";
    if (j.name.empty()) fail("a joint has an empty name");
    if (!joints.insert(j.name).second) fail(where + "duplicate joint name");
    if (j.parent != "ground" && !bodies.count(j.parent))
      fail(where + "unknown parent body '" + j.parent + "'");
    if (!bodies.count(j.child)) fail(where + "unknown child body '" + j.child + "'");
    if (j.child == j.parent) fail(where + "a body cannot be its own parent");
    if (!parent_of.emplace(j.child, j.parent).second)
      fail(where + "body '" + j.child + "' already has a joint (each body needs exactly one)");
    if (!(j.location_in_parent.allFinite() && j.orientation_in_parent.allFinite() &&
          j.location_in_child.allFinite() && j.orientation_in_child.allFinite()))
      fail(where + "a frame location or orientation is not finite");
    for (size_t k = 0; k < j.steps.size(); ++k) {
      const JointStepSpec& s = j.steps[k];
      const std::string at = where + "step " + std::to_string(k + 1) + ": ";
      if (!s.axis.allFinite() || s.axis.norm() < 1e-12) fail(at + "axis must be a non-zero vector");
      if (s.coordinate.empty()) {
        if (!std::isfinite(s.value)) fail(at + "locked value is not finite");
        continue;
      }
      if (!coordinates.insert(s.coordinate).second)
        fail(at + "duplicate coordinate name '" + s.coordinate + "'");
      if (!(std::isfinite(s.lower) && std::isfinite(s.upper) && std::isfinite(s.default_value)))
        fail(at + "coordinate '" + s.coordinate + "': range and default must be finite");
      if (s.lower > s.upper)
        fail(at + "coordinate '" + s.coordinate + "': range lower " + fmt(s.lower) + " > upper " +
             fmt(s.upper));
      if (s.default_value < s.lower || s.default_value > s.upper)
        fail(at + "coordinate '" + s.coordinate + "': default " + fmt(s.default_value) + " outside range [" +
             fmt(s.lower) + ", " + fmt(s.upper) + "]");
    }
  }
  for (const BodySpec& b : spec_.bodies)
    if (!parent_of.count(b.name)) fail("body '" + b.name + "': has no joint connecting it to a parent");
  // Every body must reach the ground (no cycles).
  for (const BodySpec& b : spec_.bodies) {
    std::string at = b.name;
    for (size_t steps = 0; at != "ground"; ++steps) {
      if (steps > spec_.bodies.size()) fail("body '" + b.name + "': the joints form a loop, not a tree");
      at = parent_of.at(at);
    }
  }
  std::set<std::string> points;
  for (const PointSpec& p : spec_.points) {
    if (p.name.empty()) fail("a point has an empty name");
    if (!points.insert(p.name).second) fail("point '" + p.name + "': duplicate point name");
    if (!bodies.count(p.body)) fail("point '" + p.name + "': unknown body '" + p.body + "'");
    if (!p.location.allFinite()) fail("point '" + p.name + "': location is not finite");
    if (!(p.radius >= 0.0)) fail("point '" + p.name + "': radius " + fmt(p.radius) + " must be >= 0");
  }
}

void Model::compile() {
  const int nb = numBodies();
  std::map<std::string, int> body_index;
  for (int b = 0; b < nb; ++b) body_index[spec_.bodies[b].name] = b;
  body_frames_.assign(nb, BodyFrame{-1, Mat3::Identity(), Vec3::Zero()});
  std::vector<bool> placed(nb, false);
  std::vector<bool> joint_done(spec_.joints.size(), false);

  // Stable topological order: file order wherever the file already lists parents first.
  for (size_t done = 0; done < spec_.joints.size();) {
    for (size_t ji = 0; ji < spec_.joints.size(); ++ji) {
      const JointSpec& j = spec_.joints[ji];
      if (joint_done[ji]) continue;
      const bool from_ground = j.parent == "ground";
      if (!from_ground && !placed[body_index[j.parent]]) continue;

      // Joint frame in the parent link frame.
      int parent_link = -1;
      Mat3 r = rotationXYZ(j.orientation_in_parent);
      Vec3 p = j.location_in_parent;
      if (!from_ground) {
        const BodyFrame& pf = body_frames_[body_index[j.parent]];
        parent_link = pf.link;
        p = pf.rotation * p + pf.translation;
        r = pf.rotation * r;
      }
      int last = parent_link;
      for (const JointStepSpec& s : j.steps) {
        const Vec3 axis = s.axis.normalized();
        if (s.coordinate.empty()) {  // locked: fold into the pending placement
          if (s.type == MotionType::Rotation)
            r = r * Eigen::AngleAxisd(s.value, axis).toRotationMatrix();
          else
            p = p + r * axis * s.value;
          continue;
        }
        Link link;
        link.parent = last;
        link.rotation = r;
        link.translation = p;
        link.type = s.type;
        link.axis = axis;
        link.coordinate = nq();
        coordinates_.push_back(
            Coordinate{s.coordinate, s.type, s.default_value, s.lower, s.upper, static_cast<int>(ji)});
        links_.push_back(link);
        last = numLinks() - 1;
        r.setIdentity();
        p.setZero();
      }
      if (last < 0) {  // welded to the ground: a fixed link holds it
        Link link;
        link.rotation = r;
        link.translation = p;
        links_.push_back(link);
        last = numLinks() - 1;
        r.setIdentity();
        p.setZero();
      }
      const Mat3 rc = rotationXYZ(j.orientation_in_child);
      const int child = body_index[j.child];
      BodyFrame& f = body_frames_[child];
      f.link = last;
      f.rotation = r * rc.transpose();
      f.translation = p - f.rotation * j.location_in_child;
      const BodySpec& b = spec_.bodies[child];
      addInertia(links_[last], b.mass, f.rotation * b.com + f.translation,
                 f.rotation * b.inertia * f.rotation.transpose());
      placed[child] = true;
      joint_done[ji] = true;
      ++done;
    }
  }
  point_bodies_.clear();
  for (const PointSpec& pt : spec_.points) point_bodies_.push_back(body_index[pt.body]);
}

int Model::bodyIndex(const std::string& name) const {
  for (int i = 0; i < numBodies(); ++i)
    if (spec_.bodies[i].name == name) return i;
  fail("model '" + spec_.name + "': no body named '" + name + "'");
  return -1;
}

int Model::coordinateIndex(const std::string& name) const {
  for (int i = 0; i < nq(); ++i)
    if (coordinates_[i].name == name) return i;
  fail("model '" + spec_.name + "': no coordinate named '" + name + "'");
  return -1;
}

int Model::pointIndex(const std::string& name) const {
  for (size_t i = 0; i < spec_.points.size(); ++i)
    if (spec_.points[i].name == name) return static_cast<int>(i);
  fail("model '" + spec_.name + "': no point named '" + name + "'");
  return -1;
}

int Model::jointIndex(const std::string& name) const {
  for (size_t i = 0; i < spec_.joints.size(); ++i)
    if (spec_.joints[i].name == name) return static_cast<int>(i);
  fail("model '" + spec_.name + "': no joint named '" + name + "'");
  return -1;
}

bool Model::hasBody(const std::string& name) const {
  return std::any_of(spec_.bodies.begin(), spec_.bodies.end(),
                     [&](const BodySpec& b) { return b.name == name; });
}

bool Model::hasCoordinate(const std::string& name) const {
  return std::any_of(coordinates_.begin(), coordinates_.end(),
                     [&](const Coordinate& c) { return c.name == name; });
}

double Model::totalMass() const {
  double m = 0.0;
  for (const BodySpec& b : spec_.bodies) m += b.mass;
  return m;
}

Eigen::VectorXd Model::defaultConfiguration() const {
  Eigen::VectorXd q(nq());
  for (int i = 0; i < nq(); ++i) q[i] = coordinates_[i].default_value;
  return q;
}

Eigen::VectorXd Model::lowerBounds() const {
  Eigen::VectorXd q(nq());
  for (int i = 0; i < nq(); ++i) q[i] = coordinates_[i].lower;
  return q;
}

Eigen::VectorXd Model::upperBounds() const {
  Eigen::VectorXd q(nq());
  for (int i = 0; i < nq(); ++i) q[i] = coordinates_[i].upper;
  return q;
}

Vec3 Model::pointInLink(int point) const {
  const BodyFrame& f = body_frames_[point_bodies_[point]];
  return f.rotation * spec_.points[point].location + f.translation;
}

}  // namespace crutchgait::multibody
