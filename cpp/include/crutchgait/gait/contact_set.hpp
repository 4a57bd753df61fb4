// The ground contacts of a crutch-gait model: contact spheres under each foot (the model's named points
// with a radius on the calcn/toes bodies) and the tip of each crutch, each with its contact law. Evaluated
// per node, templated on the scalar, after forward kinematics with (q, qd).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "crutchgait/gait/choices.hpp"
#include "crutchgait/gait/config.hpp"
#include "crutchgait/gait/contact_law.hpp"
#include "crutchgait/gait/schedule.hpp"
#include "crutchgait/multibody/inverse_dynamics.hpp"
#include "crutchgait/multibody/kinematics.hpp"

namespace crutchgait::gait {

/// One foot or one crutch.
struct Contact {
  std::string name;  ///< foot_r, foot_l, crutch_r, crutch_l
  ContactKind kind;
  Side side;
  ContactRole role;
  Limb limb;
  std::vector<ContactSphere> spheres;  ///< feet: all spheres; crutch: the tip
  int axis_point = -1;                 ///< crutch: the point up the shaft defining the axis
  std::shared_ptr<const ContactLaw> law;
};

struct ContactSet {
  std::vector<Contact> contacts;  ///< in Limb order: foot_r, foot_l, crutch_r, crutch_l
  int sphereCount() const;
  int index(const std::string& name) const;  ///< throws naming the valid contacts
  const Contact& of(Limb limb) const { return contacts[static_cast<int>(limb)]; }
  /// Global sphere index of the first sphere of contact c.
  int firstSphere(int c) const;
  /// Global sphere index -> contact index.
  std::vector<int> sphereOwners() const;
};

/// True when every named point of the model moves in the sagittal (x-y) plane only (the 2D models): then
/// both crutches share one plane and there is no lateral force or slip to constrain. Decided from the
/// exact point velocities of each coordinate at the default configuration (2.5D arms and 3D pelvises move
/// points laterally).
bool isSagittal(const multibody::Model& model);

/// Finds the feet and crutches of a crutch-gait model (throws naming what is missing).
ContactSet contactSetFor(const multibody::Model& model, Side injured_side, const ContactConfig& config);

/// Contact forces at one state: one ExternalForce per sphere (for inverse dynamics), the resultant per
/// contact, and the height of the lowest point of every sphere (for clearance constraints).
template <class S>
struct ContactState {
  std::vector<multibody::ExternalForce<S>> external;   ///< per sphere, in contact order
  std::vector<multibody::Vector3<S>> resultant;        ///< per contact [N]
  std::vector<multibody::Vector3<S>> application;      ///< per sphere: contact point (world)
  std::vector<S> clearance;                            ///< per sphere: lowest point above ground [m]
  std::vector<multibody::Vector3<S>> centre_velocity;  ///< per sphere (world)
  /// Per sphere: velocity of the sphere's material point at the contact point (world); its horizontal
  /// part is the slip speed (zero when the sphere rolls or stands).
  std::vector<multibody::Vector3<S>> contact_point_velocity;
};

template <class S>
void evaluateContacts(const multibody::Model& model, const multibody::Data<S>& data, const ContactSet& set,
                      ContactState<S>& out) {
  using multibody::Vector3;
  out = ContactState<S>();
  for (const Contact& contact : set.contacts) {
    Vector3<S> total = Vector3<S>::Zero();
    for (const ContactSphere& sphere : contact.spheres) {
      const Vector3<S> local = sphere.location.template cast<S>();
      SphereMotion<S> motion;
      motion.centre = multibody::bodyPointPosition<S>(model, data, sphere.body, local);
      motion.centre_velocity = multibody::bodyPointVelocity<S>(model, data, sphere.body, local);
      const int link = model.bodyFrames()[sphere.body].link;
      motion.angular_velocity = data.world_rotation[link] * data.omega[link];
      motion.radius = sphere.radius;
      if (contact.law->usesAxis())
        motion.axis_point = multibody::pointPosition<S>(model, data, contact.axis_point);
      const SphereLoad<S> load = contact.law->load(motion);
      multibody::ExternalForce<S> e;
      e.body = sphere.body;
      e.point = local;
      e.force = load.force;
      e.moment = (load.point - motion.centre).cross(load.force);
      out.external.push_back(e);
      out.application.push_back(load.point);
      out.clearance.push_back(motion.centre.y() - S(sphere.radius));
      out.centre_velocity.push_back(motion.centre_velocity);
      out.contact_point_velocity.push_back(motion.centre_velocity +
                                           motion.angular_velocity.cross(load.point - motion.centre));
      total += load.force;
    }
    out.resultant.push_back(total);
  }
}

/// The resultant of one contact's sphere forces reduced to a force at its centre of pressure (the
/// vertical-force weighted mean of the contact points, biomech::footWrench) plus a free moment about it.
struct ContactWrench {
  Eigen::Vector3d force, point, torque;
};
ContactWrench contactWrench(const ContactSet& set, int contact, const ContactState<double>& state);

/// The same reduction for the spheres of one contact that sit on one body (calcn or toes of a foot): what
/// that body carries, for external loads applied body by body.
ContactWrench contactWrenchOnBody(const ContactSet& set, int contact, int body,
                                  const ContactState<double>& state);

/// The bodies a contact's spheres sit on, in the order they first appear.
std::vector<int> contactBodies(const Contact& contact);

}  // namespace crutchgait::gait
