// The multibody model: a user-level description (bodies, joints as sequences of elementary motions,
// coordinates, named points) and the constant, validated, compiled Model the algorithms run on.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

namespace crutchgait::multibody {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// Raised for an inconsistent model description; the message names the entry and the problem.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class MotionType { Rotation, Translation };

/// One elementary motion of a joint, applied in the frame reached by the previous steps (like one
/// transform axis of an OpenSim CustomJoint). Driven by a coordinate, or locked at a constant value.
struct JointStepSpec {
  MotionType type = MotionType::Rotation;
  Vec3 axis = Vec3::UnitZ();
  std::string coordinate;  ///< empty: locked at `value`
  double value = 0.0;      ///< locked value (rad or m); ignored when a coordinate drives the step
  double default_value = 0.0;
  double lower = -3.14159265358979;  ///< coordinate range (rad or m)
  double upper = 3.14159265358979;
};

/// A joint connects `child` to `parent` ("ground" for the root). Frames follow OpenSim: the joint frame
/// sits at `location_in_parent`/`orientation_in_parent` in the parent body frame, and the child body frame
/// is offset from the moving joint frame by `location_in_child`/`orientation_in_child` (the child body's
/// description of the same joint frame). Orientations are body-fixed X-Y-Z Euler angles in radians.
/// No steps = a weld.
struct JointSpec {
  std::string name;
  std::string parent;
  std::string child;
  Vec3 location_in_parent = Vec3::Zero();
  Vec3 orientation_in_parent = Vec3::Zero();
  Vec3 location_in_child = Vec3::Zero();
  Vec3 orientation_in_child = Vec3::Zero();
  std::vector<JointStepSpec> steps;
};

struct BodySpec {
  std::string name;
  double mass = 0.0;
  Vec3 com = Vec3::Zero();      ///< in the body frame
  Mat3 inertia = Mat3::Zero();  ///< about the centre of mass, body axes
};

/// A named body-fixed point (contact sphere centre, crutch tip, marker).
struct PointSpec {
  std::string name;
  std::string body;
  Vec3 location = Vec3::Zero();
  double radius = 0.0;  ///< sphere radius for contact points, 0 for plain points
};

struct ModelSpec {
  std::string name = "model";
  Vec3 gravity = Vec3(0.0, -9.80665, 0.0);  ///< y up, as in OpenSim
  std::vector<BodySpec> bodies;             ///< any order; parents are resolved by name
  std::vector<JointSpec> joints;            ///< exactly one per body
  std::vector<PointSpec> points;
};

/// A generalized coordinate of the compiled model.
struct Coordinate {
  std::string name;
  MotionType type;
  double default_value;
  double lower;
  double upper;
  int joint;  ///< index into Model::joints()
};

/// One single-DOF (or fixed) link of the compiled kinematic tree. Multi-DOF joints become chains of
/// massless links; a body's inertia sits on the last link of its joint.
struct Link {
  int parent = -1;                   ///< link index, -1 = ground
  Mat3 rotation = Mat3::Identity();  ///< placement in the parent link frame before the motion
  Vec3 translation = Vec3::Zero();
  MotionType type = MotionType::Rotation;
  Vec3 axis = Vec3::UnitZ();  ///< motion axis in this link's frame
  int coordinate = -1;        ///< -1: fixed link
  double mass = 0.0;
  Vec3 com = Vec3::Zero();      ///< in the link frame
  Mat3 inertia = Mat3::Zero();  ///< about the centre of mass, link axes
};

/// Where a body frame sits: on a link, with a constant offset.
struct BodyFrame {
  int link;
  Mat3 rotation;  ///< body axes in link axes
  Vec3 translation;
};

/// A validated, compiled model. Constant once built; algorithms take it by const reference and do their
/// work in a separate Data<Scalar> workspace.
class Model {
 public:
  explicit Model(ModelSpec spec);

  const ModelSpec& spec() const { return spec_; }
  const std::string& name() const { return spec_.name; }
  const Vec3& gravity() const { return spec_.gravity; }

  int nq() const { return static_cast<int>(coordinates_.size()); }
  int numBodies() const { return static_cast<int>(spec_.bodies.size()); }
  int numLinks() const { return static_cast<int>(links_.size()); }

  const std::vector<Coordinate>& coordinates() const { return coordinates_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<BodyFrame>& bodyFrames() const { return body_frames_; }
  const std::vector<BodySpec>& bodies() const { return spec_.bodies; }
  const std::vector<JointSpec>& joints() const { return spec_.joints; }
  const std::vector<PointSpec>& points() const { return spec_.points; }

  /// Index lookups; throw ModelError naming the missing entry.
  int bodyIndex(const std::string& name) const;
  int coordinateIndex(const std::string& name) const;
  int pointIndex(const std::string& name) const;
  int jointIndex(const std::string& name) const;
  bool hasBody(const std::string& name) const;
  bool hasCoordinate(const std::string& name) const;

  double totalMass() const;
  Eigen::VectorXd defaultConfiguration() const;
  Eigen::VectorXd lowerBounds() const;
  Eigen::VectorXd upperBounds() const;

  /// The point's location in its body's link frame, and that link.
  Vec3 pointInLink(int point) const;
  int pointLink(int point) const { return body_frames_[point_bodies_[point]].link; }
  int pointBody(int point) const { return point_bodies_[point]; }

 private:
  void validate() const;
  void compile();

  ModelSpec spec_;
  std::vector<Coordinate> coordinates_;
  std::vector<Link> links_;
  std::vector<BodyFrame> body_frames_;  ///< one per body, same order as spec_.bodies
  std::vector<int> point_bodies_;
};

/// Rotation matrix of body-fixed X-Y-Z Euler angles (OpenSim's orientation convention).
Mat3 rotationXYZ(const Vec3& angles);
/// Inverse of rotationXYZ (angles in (-pi, pi]).
Vec3 eulerXYZ(const Mat3& rotation);

}  // namespace crutchgait::multibody
