// The ground contacts of a crutch-gait model: contact spheres under each foot (the model's named points
// with a radius on the calcn/toes bodies) and the tip of each crutch, with their contact laws. Evaluated per
// node, templated on the scalar, after forward kinematics with (q, qd).
#pragma once

#include <string>
#include <vector>

#include "crutchgait/biomech/crutch_contact.hpp"
#include "crutchgait/biomech/foot_contact.hpp"
#include "crutchgait/gait/config.hpp"
#include "crutchgait/gait/schedule.hpp"
#include "crutchgait/multibody/inverse_dynamics.hpp"

namespace crutchgait::gait {

struct ContactSphere {
  int point;  ///< model point index (the sphere centre)
  int body;
  multibody::Vec3 location;  ///< centre in the body frame
  double radius;
};

/// One foot or one crutch.
struct Contact {
  std::string name;  ///< foot_r, foot_l, crutch_r, crutch_l
  std::string kind;  ///< foot, crutch
  std::string side;  ///< right, left
  std::string role;  ///< healthy, injured, crutch
  ContactGroup group;
  std::vector<ContactSphere> spheres;  ///< feet: all spheres; crutch: the tip
  int axis_point = -1;                 ///< crutch: the point up the shaft defining the axis
};

struct ContactSet {
  std::vector<Contact> contacts;
  biomech::SphereContactParameters foot;
  biomech::CrutchContactParameters crutch;
  int sphereCount() const;
  int index(const std::string& name) const;  ///< throws naming the valid contacts
};

/// True when every named point of the model moves in the sagittal (x-y) plane only (the 2D models): then
/// both crutches share one plane and there is no lateral force or slip to constrain. Decided from the
/// exact point velocities of each coordinate at the default configuration (2.5D arms and 3D pelvises move
/// points laterally).
bool isSagittal(const multibody::Model& model);

/// Finds the feet and crutches of a crutch-gait model (throws naming what is missing).
ContactSet contactSetFor(const multibody::Model& model, const std::string& injured_side,
                         const ContactConfig& config);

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
  out.external.clear();
  out.resultant.clear();
  out.application.clear();
  out.clearance.clear();
  out.centre_velocity.clear();
  out.contact_point_velocity.clear();
  for (const Contact& contact : set.contacts) {
    Vector3<S> total = Vector3<S>::Zero();
    for (const ContactSphere& sphere : contact.spheres) {
      const Vector3<S> local = sphere.location.template cast<S>();
      const Vector3<S> centre = multibody::bodyPointPosition<S>(model, data, sphere.body, local);
      const Vector3<S> velocity = multibody::bodyPointVelocity<S>(model, data, sphere.body, local);
      const int link = model.bodyFrames()[sphere.body].link;
      const Vector3<S> omega = data.world_rotation[link] * data.omega[link];
      Vector3<S> force, point;
      if (contact.kind == "foot") {
        const auto f = biomech::sphereContactForce<S>(set.foot, centre, velocity, omega, sphere.radius);
        force = f.force;
        point = f.point;
      } else {
        // The axial law acts at the bottom of the rubber tip.
        const Vector3<S> down = Vector3<S>(S(0), S(-sphere.radius), S(0));
        const Vector3<S> bottom = centre + down;
        // Penetration from the bottom of the tip, direction along the crutch axis (tip centre -> axis point):
        // shifting the axis point by the same offset keeps the law's direction on the shaft.
        const Vector3<S> axis_point = multibody::pointPosition<S>(model, data, contact.axis_point) + down;
        const auto f =
            biomech::crutchContactForce<S>(set.crutch, bottom, velocity + omega.cross(down), axis_point);
        force = f.force;
        point = bottom;
      }
      multibody::ExternalForce<S> e;
      e.body = sphere.body;
      e.point = local;
      e.force = force;
      e.moment = (point - centre).cross(force);
      out.external.push_back(e);
      out.application.push_back(point);
      out.clearance.push_back(centre.y() - S(sphere.radius));
      out.centre_velocity.push_back(velocity);
      out.contact_point_velocity.push_back(velocity + omega.cross(point - centre));
      total += force;
    }
    out.resultant.push_back(total);
  }
}

}  // namespace crutchgait::gait
