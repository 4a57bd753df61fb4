#include "crutchgait/io/osim_export.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <vector>

#include "crutchgait/io/xml_text.hpp"

namespace crutchgait::io {

using multibody::JointSpec;
using multibody::JointStepSpec;
using multibody::Mat3;
using multibody::Model;
using multibody::MotionType;
using multibody::Vec3;

namespace {

/// A rigid transform: rotation and translation of a frame in its parent.
struct Pose {
  Mat3 rotation = Mat3::Identity();
  Vec3 translation = Vec3::Zero();

  Pose operator*(const Pose& other) const {
    return Pose{rotation * other.rotation, translation + rotation * other.translation};
  }
  Pose inverse() const { return Pose{rotation.transpose(), -(rotation.transpose() * translation)}; }
};

Pose poseOf(const Vec3& location, const Vec3& orientation) {
  return Pose{multibody::rotationXYZ(orientation), location};
}

Pose lockedStepPose(const JointStepSpec& step) {
  const Vec3 axis = step.axis.normalized();
  if (step.type == MotionType::Rotation)
    return Pose{Eigen::AngleAxisd(step.value, axis).toRotationMatrix(), Vec3::Zero()};
  return Pose{Mat3::Identity(), axis * step.value};
}

/// Body-fixed X-Y-Z angles (OpenSim's orientation), with atan2 for the middle angle to keep full precision.
Vec3 orientationXYZ(const Mat3& r) {
  const double b = std::atan2(r(0, 2), std::hypot(r(1, 2), r(2, 2)));
  if (std::hypot(r(1, 2), r(2, 2)) < 1e-12) return Vec3(std::atan2(r(2, 1), r(1, 1)), b, 0.0);
  return Vec3(std::atan2(-r(1, 2), r(2, 2)), b, std::atan2(-r(0, 1), r(0, 0)));
}

/// One TransformAxis of a SpatialTransform: a coordinate (linear function, slope 1) or a constant.
struct TransformAxis {
  Vec3 axis;
  std::string coordinate;  ///< empty: Constant(value)
  double value = 0.0;
};

/// How a user joint maps onto OpenSim: offset frames and up to three rotations and translations.
struct OsimJoint {
  Pose parent_offset;  ///< joint frame in the parent body (or ground)
  Pose child_offset;   ///< joint frame in the child body
  std::vector<TransformAxis> rotations, translations;
  std::vector<const JointStepSpec*> coordinates;  ///< driven steps, in step order
};

OsimJoint mapJoint(const JointSpec& joint) {
  OsimJoint out;
  out.parent_offset = poseOf(joint.location_in_parent, joint.orientation_in_parent);
  out.child_offset = poseOf(joint.location_in_child, joint.orientation_in_child);
  const auto& steps = joint.steps;
  const auto driven = [](const JointStepSpec& s) { return !s.coordinate.empty(); };
  const auto first = std::find_if(steps.begin(), steps.end(), driven);
  if (first == steps.end()) {  // a weld: every locked step goes into the parent offset
    for (const auto& s : steps) out.parent_offset = out.parent_offset * lockedStepPose(s);
    return out;
  }
  const auto last = std::find_if(steps.rbegin(), steps.rend(), driven).base() - 1;
  for (auto s = steps.begin(); s != first; ++s) out.parent_offset = out.parent_offset * lockedStepPose(*s);
  Pose trailing;
  for (auto s = last + 1; s != steps.end(); ++s) trailing = trailing * lockedStepPose(*s);

  // Locked rotations between the driven steps are moved behind the last driven rotation: a rotation L
  // followed by R(angle, n) equals R(angle, L n) followed by L, so every later axis turns by the locked
  // rotations met so far. They must not stay as Constant rotation axes: Simbody's FunctionBased mobilizer
  // (OpenSim's CustomJoint) leaves constant angles out of its velocity Jacobian, so OpenSim's velocities and
  // dynamics would disagree with its own positions.
  const std::string where = "OpenSim export: joint '" + joint.name + "': ";
  Mat3 locked_rotation = Mat3::Identity();  // product of the locked rotations met so far
  bool rotating = false;
  for (auto s = first; s != last + 1; ++s) {
    const Vec3 axis = s->axis.normalized();
    const size_t index = static_cast<size_t>(s - steps.begin()) + 1;
    if (s->type == MotionType::Translation) {
      if (rotating)
        throw ExportError(where + "step " + std::to_string(index) +
                          " translates after a coordinate-driven rotation; OpenSim's CustomJoint applies all "
                          "rotations after the translations, so this sequence has no equivalent");
      out.translations.push_back(TransformAxis{locked_rotation * axis, s->coordinate, s->value});
    } else if (driven(*s)) {
      rotating = true;
      out.rotations.push_back(TransformAxis{locked_rotation * axis, s->coordinate, 0.0});
    } else {
      locked_rotation = locked_rotation * Eigen::AngleAxisd(s->value, axis).toRotationMatrix();
    }
    if (driven(*s)) out.coordinates.push_back(&*s);
  }
  // OpenSim's moving frame is the one before the moved locked rotations and the trailing steps; its pose in
  // the child body follows.
  out.child_offset = out.child_offset * (Pose{locked_rotation, Vec3::Zero()} * trailing).inverse();
  if (out.rotations.size() > 3 || out.translations.size() > 3)
    throw ExportError(where + "needs " + std::to_string(out.rotations.size()) + " rotations and " +
                      std::to_string(out.translations.size()) +
                      " translations; an OpenSim CustomJoint has at most 3 of each");
  return out;
}

/// Fill unused transform axes with unit axes independent of the used ones (OpenSim needs all six).
void completeAxes(std::vector<TransformAxis>& axes) {
  std::vector<Vec3> basis;
  for (const auto& a : axes) {
    Vec3 v = a.axis;
    for (const auto& b : basis) v -= v.dot(b) * b;
    if (v.norm() > 1e-9) basis.push_back(v.normalized());
  }
  while (axes.size() < 3) {
    Vec3 best = Vec3::UnitX();
    double best_norm = -1.0;
    const Vec3 candidates[3] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
    for (const Vec3& candidate : candidates) {
      Vec3 v = candidate;
      for (const auto& b : basis) v -= v.dot(b) * b;
      if (v.norm() > best_norm) best_norm = v.norm(), best = v;
    }
    best.normalize();
    basis.push_back(best);
    axes.push_back(TransformAxis{best, "", 0.0});
  }
}

std::string tag(const std::string& name, const std::string& value) {
  return "<" + name + ">" + value + "</" + name + ">";
}

class OsimWriter {
 public:
  OsimWriter(const Model& model, const std::vector<OsimActuator>& actuators)
      : model_(model), actuators_(actuators) {}

  std::string write() {
    out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n";
    out_ << "<OpenSimDocument Version=\"40000\">\n";
    out_ << "  <Model name=\"" << detail::xmlEscape(model_.name()) << "\">\n";
    out_ << "    <credits>Exported by crutchgait</credits>\n";
    out_ << "    <length_units>meters</length_units>\n";
    out_ << "    <force_units>N</force_units>\n";
    out_ << "    " << tag("gravity", detail::vector3(model_.gravity())) << "\n";
    out_ << "    <Ground name=\"ground\"/>\n";
    writeBodies();
    writeJoints();
    writeActuators();
    writeMarkers();
    writeContactSpheres();
    out_ << "  </Model>\n";
    out_ << "</OpenSimDocument>\n";
    return out_.str();
  }

 private:
  void writeBodies() {
    out_ << "    <BodySet name=\"bodyset\">\n      <objects>\n";
    for (const auto& b : model_.bodies()) {
      const Mat3& i = b.inertia;
      out_ << "        <Body name=\"" << detail::xmlEscape(b.name) << "\">\n";
      out_ << "          " << tag("mass", detail::number(b.mass)) << "\n";
      out_ << "          " << tag("mass_center", detail::vector3(b.com)) << "\n";
      out_ << "          "
           << tag("inertia", detail::vector3(i.diagonal()) + " " + detail::number(i(0, 1)) + " " +
                                 detail::number(i(0, 2)) + " " + detail::number(i(1, 2)))
           << "\n";
      out_ << "        </Body>\n";
    }
    out_ << "      </objects>\n      <groups/>\n    </BodySet>\n";
  }

  void writeJoints() {
    out_ << "    <JointSet name=\"jointset\">\n      <objects>\n";
    for (int j : parentsFirst()) writeJoint(model_.joints()[j]);
    out_ << "      </objects>\n      <groups/>\n    </JointSet>\n";
  }

  void writeJoint(const JointSpec& joint) {
    const OsimJoint mapped = mapJoint(joint);
    const bool weld = mapped.coordinates.empty();
    const std::string type = weld ? "WeldJoint" : "CustomJoint";
    const std::string parent_frame = joint.parent + "_offset";
    const std::string child_frame = joint.child + "_offset";
    out_ << "        <" << type << " name=\"" << detail::xmlEscape(joint.name) << "\">\n";
    out_ << "          " << tag("socket_parent_frame", detail::xmlEscape(parent_frame)) << "\n";
    out_ << "          " << tag("socket_child_frame", detail::xmlEscape(child_frame)) << "\n";
    if (!weld) writeCoordinates(mapped);
    out_ << "          <frames>\n";
    writeOffsetFrame(parent_frame, joint.parent == "ground" ? "/ground" : "/bodyset/" + joint.parent,
                     mapped.parent_offset);
    writeOffsetFrame(child_frame, "/bodyset/" + joint.child, mapped.child_offset);
    out_ << "          </frames>\n";
    if (!weld) writeSpatialTransform(mapped);
    out_ << "        </" << type << ">\n";
  }

  void writeCoordinates(const OsimJoint& mapped) {
    out_ << "          <coordinates>\n";
    for (const JointStepSpec* s : mapped.coordinates) {
      out_ << "            <Coordinate name=\"" << detail::xmlEscape(s->coordinate) << "\">\n";
      out_ << "              " << tag("default_value", detail::number(s->default_value)) << "\n";
      out_ << "              " << tag("default_speed_value", "0") << "\n";
      out_ << "              " << tag("range", detail::number(s->lower) + " " + detail::number(s->upper))
           << "\n";
      out_ << "              " << tag("clamped", "true") << "\n";
      out_ << "              " << tag("locked", "false") << "\n";
      out_ << "            </Coordinate>\n";
    }
    out_ << "          </coordinates>\n";
  }

  void writeOffsetFrame(const std::string& name, const std::string& parent, const Pose& pose) {
    out_ << "            <PhysicalOffsetFrame name=\"" << detail::xmlEscape(name) << "\">\n";
    out_ << "              " << tag("socket_parent", detail::xmlEscape(parent)) << "\n";
    out_ << "              " << tag("translation", detail::vector3(pose.translation)) << "\n";
    out_ << "              " << tag("orientation", detail::vector3(orientationXYZ(pose.rotation))) << "\n";
    out_ << "            </PhysicalOffsetFrame>\n";
  }

  void writeSpatialTransform(const OsimJoint& mapped) {
    std::vector<TransformAxis> rotations = mapped.rotations, translations = mapped.translations;
    completeAxes(rotations);
    completeAxes(translations);
    out_ << "          <SpatialTransform>\n";
    for (int k = 0; k < 3; ++k) writeTransformAxis("rotation" + std::to_string(k + 1), rotations[k]);
    for (int k = 0; k < 3; ++k) writeTransformAxis("translation" + std::to_string(k + 1), translations[k]);
    out_ << "          </SpatialTransform>\n";
  }

  void writeTransformAxis(const std::string& name, const TransformAxis& axis) {
    out_ << "            <TransformAxis name=\"" << name << "\">\n";
    out_ << "              " << tag("coordinates", detail::xmlEscape(axis.coordinate)) << "\n";
    out_ << "              " << tag("axis", detail::vector3(axis.axis)) << "\n";
    if (axis.coordinate.empty())
      out_ << "              <Constant name=\"function\">" << tag("value", detail::number(axis.value))
           << "</Constant>\n";
    else
      out_ << "              <LinearFunction name=\"function\">" << tag("coefficients", "1 0")
           << "</LinearFunction>\n";
    out_ << "            </TransformAxis>\n";
  }

  /// Torque = control x optimal force, the bound of the engine's torque; controls unbounded, as passive
  /// torques (part of the engine's actuator torque) may add to the bound.
  void writeActuators() {
    out_ << "    <ForceSet name=\"forceset\">\n      <objects>\n";
    for (const OsimActuator& a : actuators_) {
      out_ << "        <CoordinateActuator name=\"" << detail::xmlEscape(osimActuatorName(a.coordinate))
           << "\">\n";
      out_ << "          " << tag("coordinate", detail::xmlEscape(a.coordinate)) << "\n";
      out_ << "          " << tag("optimal_force", detail::number(a.optimal_force)) << "\n";
      out_ << "        </CoordinateActuator>\n";
    }
    out_ << "      </objects>\n      <groups/>\n    </ForceSet>\n";
  }

  void writeMarkers() {
    out_ << "    <MarkerSet name=\"markerset\">\n      <objects>\n";
    for (const auto& p : model_.points()) {
      out_ << "        <Marker name=\"" << detail::xmlEscape(p.name) << "\">\n";
      out_ << "          " << tag("socket_parent_frame", "/bodyset/" + detail::xmlEscape(p.body)) << "\n";
      out_ << "          " << tag("location", detail::vector3(p.location)) << "\n";
      out_ << "          " << tag("fixed", "false") << "\n";
      out_ << "        </Marker>\n";
    }
    out_ << "      </objects>\n      <groups/>\n    </MarkerSet>\n";
  }

  /// Points with a radius are contact spheres; OpenSim shows them and its contact models can use them.
  void writeContactSpheres() {
    out_ << "    <ContactGeometrySet name=\"contactgeometryset\">\n      <objects>\n";
    for (const auto& p : model_.points()) {
      if (p.radius <= 0.0) continue;
      out_ << "        <ContactSphere name=\"" << detail::xmlEscape(p.name) << "\">\n";
      out_ << "          " << tag("socket_frame", "/bodyset/" + detail::xmlEscape(p.body)) << "\n";
      out_ << "          " << tag("location", detail::vector3(p.location)) << "\n";
      out_ << "          " << tag("orientation", "0 0 0") << "\n";
      out_ << "          " << tag("radius", detail::number(p.radius)) << "\n";
      out_ << "        </ContactSphere>\n";
    }
    out_ << "      </objects>\n      <groups/>\n    </ContactGeometrySet>\n";
  }

  /// Joint indices ordered so that every parent body is connected before its children.
  std::vector<int> parentsFirst() const {
    const auto& joints = model_.joints();
    std::vector<int> order;
    std::map<std::string, bool> placed{{"ground", true}};
    std::vector<bool> done(joints.size(), false);
    while (order.size() < joints.size()) {
      for (size_t j = 0; j < joints.size(); ++j) {
        if (done[j] || !placed.count(joints[j].parent)) continue;
        order.push_back(static_cast<int>(j));
        placed[joints[j].child] = true;
        done[j] = true;
      }
    }
    return order;
  }

  const Model& model_;
  const std::vector<OsimActuator>& actuators_;
  std::ostringstream out_;
};

void checkActuators(const Model& model, const std::vector<OsimActuator>& actuators) {
  for (const OsimActuator& a : actuators) {
    if (!model.hasCoordinate(a.coordinate))
      throw std::invalid_argument("OpenSim export: an actuator on '" + a.coordinate +
                                  "', which is no coordinate of model '" + model.name() + "'");
    if (!(a.optimal_force > 0.0) || !std::isfinite(a.optimal_force))
      throw std::invalid_argument("OpenSim export: the actuator on '" + a.coordinate +
                                  "' has optimal force " + detail::number(a.optimal_force) +
                                  ", expected a positive number");
  }
}

}  // namespace

std::string osimActuatorName(const std::string& coordinate) {
  return coordinate + "_actuator";
}

std::string osimStatePath(const Model& model, const std::string& coordinate, const std::string& variable) {
  for (const JointSpec& joint : model.joints())
    for (const JointStepSpec& step : joint.steps)
      if (step.coordinate == coordinate) return "/jointset/" + joint.name + "/" + coordinate + "/" + variable;
  throw std::invalid_argument("osimStatePath: no joint of model '" + model.name() + "' drives '" +
                              coordinate + "'");
}

std::string modelToOsim(const Model& model, const std::vector<OsimActuator>& actuators) {
  checkActuators(model, actuators);
  return OsimWriter(model, actuators).write();
}

void writeOsim(const Model& model, const std::string& path) {
  detail::writeTextFile(modelToOsim(model), path, "OpenSim model of '" + model.name() + "'");
}

}  // namespace crutchgait::io
