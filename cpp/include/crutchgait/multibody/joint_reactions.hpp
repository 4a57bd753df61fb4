// Joint reaction loads: the force and moment each joint transmits from its parent body to its child body,
// read off the backward pass of the recursive Newton-Euler algorithm (inverse_dynamics.hpp).
//
// The load is everything the joint carries: the constraint force and moment that hold the joint together
// and the generalized forces along its coordinates (the joint's actuator and passive torques), as OpenSim's
// JointReaction analysis reports it when those torques are CoordinateActuators. It acts on the child at
// the joint centre, the origin of the joint frame on the child (OpenSim's child frame of the joint).
#pragma once

#include <vector>

#include "crutchgait/multibody/inverse_dynamics.hpp"

namespace crutchgait::multibody {

/// The load a joint applies to its child body, in world coordinates, the moment about `centre` (the joint
/// centre in the world); `child_rotation` (world_R_body) expresses it in the child body's frame.
template <class S>
struct JointReaction {
  Vector3<S> force = Vector3<S>::Zero();
  Vector3<S> moment = Vector3<S>::Zero();
  Vector3<S> centre = Vector3<S>::Zero();
  Matrix3<S> child_rotation = Matrix3<S>::Identity();
};

namespace detail {

/// The tree of bodies over the compiled links: what a joint's load gathers.
struct JointTree {
  std::vector<int> child;        ///< per joint: its child body
  std::vector<int> parent_body;  ///< per body: its parent body, -1 = ground
  std::vector<int> link_joint;   ///< per link: the joint that made it
};

inline JointTree jointTree(const Model& model) {
  JointTree t;
  t.parent_body.assign(model.numBodies(), -1);
  for (const JointSpec& j : model.joints()) {
    const int child = model.bodyIndex(j.child);
    t.child.push_back(child);
    t.parent_body[child] = j.parent == "ground" ? -1 : model.bodyIndex(j.parent);
  }
  t.link_joint.assign(model.numLinks(), -1);
  for (int i = 0; i < model.numLinks(); ++i)
    if (model.links()[i].coordinate >= 0)
      t.link_joint[i] = model.coordinates()[model.links()[i].coordinate].joint;
  // A fixed link holds a body welded to the ground: it belongs to that weld.
  for (size_t j = 0; j < t.child.size(); ++j) {
    const int link = model.bodyFrames()[t.child[j]].link;
    if (t.link_joint[link] < 0 && model.joints()[j].parent == "ground")
      t.link_joint[link] = static_cast<int>(j);
  }
  return t;
}

/// Whether `body` is `root` or one of its descendants.
inline bool inSubtree(const JointTree& t, int body, int root) {
  for (int b = body; b >= 0; b = t.parent_body[b])
    if (b == root) return true;
  return false;
}

/// The load on the subtree of `child`, a body welded to its parent and so sharing the parent's link:
/// the inertial forces of the subtree's bodies on that link, less their external forces, plus what the
/// links hanging from them carry. Link frame, moment about the link origin.
template <class S>
void weldedSubtreeLoad(const Model& model, const Data<S>& data, const std::vector<ExternalForce<S>>& external,
                       const JointTree& tree, int child, Vector3<S>& moment, Vector3<S>& force) {
  const int link = model.bodyFrames()[child].link;
  moment.setZero();
  force.setZero();
  Vector3<S> m, f;
  for (int b = 0; b < model.numBodies(); ++b) {
    const BodyFrame& frame = model.bodyFrames()[b];
    if (frame.link != link || !inSubtree(tree, b, child)) continue;
    const BodySpec& body = model.bodies()[b];
    Link mass;  // the body's own mass, in the link frame
    mass.mass = body.mass;
    mass.com = frame.rotation * body.com + frame.translation;
    mass.inertia = frame.rotation * body.inertia * frame.rotation.transpose();
    inertialForce(mass, data, link, m, f);
    moment += m;
    force += f;
  }
  for (const ExternalForce<S>& e : external) {
    if (model.bodyFrames()[e.body].link != link || !inSubtree(tree, e.body, child)) continue;
    externalInLink(model, data, e, m, f);
    moment -= m;
    force -= f;
  }
  for (int k = 0; k < model.numLinks(); ++k) {
    if (model.links()[k].parent != link || tree.link_joint[k] < 0) continue;
    const int parent = tree.parent_body[tree.child[tree.link_joint[k]]];
    if (parent < 0 || !inSubtree(tree, parent, child)) continue;
    toParent(data, k, data.moment[k], data.force[k], m, f);
    moment += m;
    force += f;
  }
}

}  // namespace detail

/// The load of every joint (model joint order) on its child, after inverseDynamics(model, data, ...) ran
/// with the same `external` forces.
template <class S>
std::vector<JointReaction<S>> jointReactions(const Model& model, const Data<S>& data,
                                             const std::vector<ExternalForce<S>>& external = {}) {
  const detail::JointTree tree = detail::jointTree(model);
  std::vector<JointReaction<S>> out(tree.child.size());
  for (size_t j = 0; j < out.size(); ++j) {
    const BodyFrame& frame = model.bodyFrames()[tree.child[j]];
    const int link = frame.link;
    // The link's subtree load when the joint made the link (it is then the child's subtree); a weld
    // between moving bodies shares the parent's link and gathers its subtree body by body.
    Vector3<S> moment = data.moment[link], force = data.force[link];
    if (tree.link_joint[link] != static_cast<int>(j))
      detail::weldedSubtreeLoad(model, data, external, tree, tree.child[j], moment, force);
    const Matrix3<S> body = frame.rotation.template cast<S>();
    const Vector3<S> centre =
        body * model.joints()[j].location_in_child.template cast<S>() + frame.translation.template cast<S>();
    const Matrix3<S>& r = data.world_rotation[link];
    out[j].force = r * force;
    out[j].moment = r * (moment - centre.cross(force));
    out[j].centre = data.world_translation[link] + r * centre;
    out[j].child_rotation = r * body;
  }
  return out;
}

}  // namespace crutchgait::multibody
