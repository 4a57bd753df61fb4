#include "crutchgait/io/urdf_export.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "crutchgait/io/xml_text.hpp"

namespace crutchgait::io {

using multibody::Link;
using multibody::Mat3;
using multibody::Model;
using multibody::MotionType;
using multibody::Vec3;

namespace {

/// URDF roll-pitch-yaw (fixed axes X, Y, Z: R = Rz(yaw) Ry(pitch) Rx(roll)) of a rotation matrix.
Vec3 rollPitchYaw(const Mat3& r) {
  const double cos_pitch = std::hypot(r(0, 0), r(1, 0));
  const double pitch = std::atan2(-r(2, 0), cos_pitch);  // atan2 keeps precision near +-90 degrees
  if (cos_pitch < 1e-12) {  // gimbal lock: only roll - yaw (or roll + yaw) is defined; put it all in yaw
    return Vec3(0.0, pitch, std::atan2(-r(0, 1), r(1, 1)));
  }
  return Vec3(std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0)));
}

std::string origin(const Vec3& xyz, const Mat3& rotation) {
  return "<origin xyz=\"" + detail::vector3(xyz) + "\" rpy=\"" + detail::vector3(rollPitchYaw(rotation)) +
         "\"/>";
}

std::string quoted(const std::string& name) {
  return "\"" + detail::xmlEscape(name) + "\"";
}

class UrdfWriter {
 public:
  explicit UrdfWriter(const Model& model) : model_(model) {}

  std::string write() {
    out_ << "<?xml version=\"1.0\"?>\n";
    out_ << "<!-- Exported by crutchgait from model '" << detail::xmlEscape(model_.name()) << "'.\n"
         << "     Moving joints are named after the model's coordinates. Gravity (not part of URDF): "
         << detail::vector3(model_.gravity()) << " m/s^2 in the ground frame. -->\n";
    out_ << "<robot name=" << quoted(model_.name()) << ">\n";
    out_ << "  <link name=\"ground\"/>\n";
    link_names_.reserve("ground");
    for (const auto& c : model_.coordinates()) joint_names_.reserve(c.name);
    for (const auto& b : model_.bodies()) link_names_.reserve(b.name);
    writeLinkFrames();
    writeBodies();
    writePoints();
    out_ << "</robot>\n";
    return out_.str();
  }

 private:
  /// One massless frame link per compiled link, joined to its parent link by the link's own motion.
  void writeLinkFrames() {
    const auto& links = model_.links();
    frame_names_.resize(links.size());
    for (size_t i = 0; i < links.size(); ++i) {
      const Link& link = links[i];
      const std::string parent = link.parent < 0 ? "ground" : frame_names_[link.parent];
      std::string joint;
      if (link.coordinate >= 0) {
        joint = model_.coordinates()[link.coordinate].name;
        frame_names_[i] = link_names_.make(joint + "_frame");
      } else {  // a body welded to the ground
        const std::string& owner = model_.joints()[ownerJoint(static_cast<int>(i))].name;
        joint = joint_names_.make(owner);
        frame_names_[i] = link_names_.make(owner + "_frame");
      }
      out_ << "  <link name=" << quoted(frame_names_[i]) << "/>\n";
      out_ << "  <joint name=" << quoted(joint) << " type=\"" << jointType(link) << "\">\n";
      out_ << "    <parent link=" << quoted(parent) << "/>\n";
      out_ << "    <child link=" << quoted(frame_names_[i]) << "/>\n";
      out_ << "    " << origin(link.translation, link.rotation) << "\n";
      if (link.coordinate >= 0) {
        const auto& c = model_.coordinates()[link.coordinate];
        out_ << "    <axis xyz=\"" << detail::vector3(link.axis) << "\"/>\n";
        // effort and velocity are required by URDF but are not model data: generous placeholders.
        out_ << "    <limit lower=\"" << detail::number(c.lower) << "\" upper=\"" << detail::number(c.upper)
             << "\" effort=\"1e6\" velocity=\"1e3\"/>\n";
      }
      out_ << "  </joint>\n";
    }
  }

  /// Each body is a link of its own with its inertial element, fixed to the frame link it rides on.
  void writeBodies() {
    for (int b = 0; b < model_.numBodies(); ++b) {
      const auto& body = model_.bodies()[b];
      const auto& frame = model_.bodyFrames()[b];
      out_ << "  <link name=" << quoted(body.name) << ">\n";
      if (body.mass > 0.0) {
        const Mat3& i = body.inertia;
        out_ << "    <inertial>\n";
        out_ << "      <origin xyz=\"" << detail::vector3(body.com) << "\" rpy=\"0 0 0\"/>\n";
        out_ << "      <mass value=\"" << detail::number(body.mass) << "\"/>\n";
        out_ << "      <inertia ixx=\"" << detail::number(i(0, 0)) << "\" ixy=\"" << detail::number(i(0, 1))
             << "\" ixz=\"" << detail::number(i(0, 2)) << "\" iyy=\"" << detail::number(i(1, 1))
             << "\" iyz=\"" << detail::number(i(1, 2)) << "\" izz=\"" << detail::number(i(2, 2)) << "\"/>\n";
        out_ << "    </inertial>\n";
      }
      out_ << "  </link>\n";
      writeFixedJoint(joint_names_.make(body.name + "_frame"), frame_names_[frame.link], body.name,
                      frame.translation, frame.rotation);
    }
  }

  /// Named points as massless marker links (a sphere visual for contact points).
  void writePoints() {
    for (const auto& point : model_.points()) {
      const std::string name = link_names_.make(point.name);
      out_ << "  <link name=" << quoted(name) << ">\n";
      if (point.radius > 0.0)
        out_ << "    <visual><geometry><sphere radius=\"" << detail::number(point.radius)
             << "\"/></geometry></visual>\n";
      out_ << "  </link>\n";
      writeFixedJoint(joint_names_.make(point.name + "_point"), point.body, name, point.location,
                      Mat3::Identity());
    }
  }

  void writeFixedJoint(const std::string& joint, const std::string& parent, const std::string& child,
                       const Vec3& xyz, const Mat3& rotation) {
    out_ << "  <joint name=" << quoted(joint) << " type=\"fixed\">\n";
    out_ << "    <parent link=" << quoted(parent) << "/>\n";
    out_ << "    <child link=" << quoted(child) << "/>\n";
    out_ << "    " << origin(xyz, rotation) << "\n";
    out_ << "  </joint>\n";
  }

  static const char* jointType(const Link& link) {
    if (link.coordinate < 0) return "fixed";
    return link.type == MotionType::Rotation ? "revolute" : "prismatic";
  }

  /// The user joint that created a fixed ground link: the joint of the first body riding on it.
  int ownerJoint(int link) const {
    for (int b = 0; b < model_.numBodies(); ++b)
      if (model_.bodyFrames()[b].link == link) {
        const std::string& body = model_.bodies()[b].name;
        for (size_t j = 0; j < model_.joints().size(); ++j)
          if (model_.joints()[j].child == body && model_.joints()[j].parent == "ground")
            return static_cast<int>(j);
      }
    throw std::logic_error("URDF export: fixed link " + std::to_string(link) +
                           " holds no ground-welded body");
  }

  const Model& model_;
  std::ostringstream out_;
  detail::UniqueNames link_names_, joint_names_;
  std::vector<std::string> frame_names_;
};

}  // namespace

std::string modelToUrdf(const Model& model) {
  return UrdfWriter(model).write();
}

void writeUrdf(const Model& model, const std::string& path) {
  detail::writeTextFile(modelToUrdf(model), path, "URDF of model '" + model.name() + "'");
}

}  // namespace crutchgait::io
