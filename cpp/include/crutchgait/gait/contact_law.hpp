// A ground contact law of the gait layer: the force on one contact sphere from its motion, and its
// inversion for the initial guess (the penetration at which a contact at rest carries a load). Two laws:
// the smooth Hunt-Crossley foot spheres and the axial crutch-tip law (contact_laws/*.cpp).
#pragma once

#include <memory>
#include <vector>

#include "crutchgait/ad/cppad.hpp"
#include "crutchgait/gait/config.hpp"
#include "crutchgait/multibody/spatial.hpp"

namespace crutchgait::gait {

struct ContactSphere {
  int point;  ///< model point index (the sphere centre)
  int body;
  multibody::Vec3 location;  ///< centre in the body frame
  double radius;
};

/// The motion of one contact sphere, world frame.
template <class S>
struct SphereMotion {
  multibody::Vector3<S> centre, centre_velocity, angular_velocity;
  double radius = 0.0;
  /// Laws acting along a shaft: the world position of the contact's axis point.
  multibody::Vector3<S> axis_point;
};

/// The force on one sphere and where it acts (world).
template <class S>
struct SphereLoad {
  multibody::Vector3<S> force, point;
};

class ContactLaw {
 public:
  virtual ~ContactLaw() = default;
  virtual SphereLoad<double> load(const SphereMotion<double>& motion) const = 0;
  virtual SphereLoad<ADScalar> load(const SphereMotion<ADScalar>& motion) const = 0;
  /// The penetration at which the contact's spheres, at rest and all equally deep, carry `load` [N]
  /// vertically (for the guess, whose contact forces then carry the weight without residual forces).
  virtual double penetrationForLoad(const std::vector<ContactSphere>& spheres, double load) const = 0;
  /// True for laws that act along the contact's axis (they need SphereMotion::axis_point).
  virtual bool usesAxis() const { return false; }
};

/// A law written once as `template <class S> SphereLoad<S> evaluate(const SphereMotion<S>&) const` in
/// `Law`, offered through both scalar overloads of ContactLaw.
template <class Law>
class ContactLawOf : public ContactLaw {
 public:
  SphereLoad<double> load(const SphereMotion<double>& m) const final { return law().evaluate(m); }
  SphereLoad<ADScalar> load(const SphereMotion<ADScalar>& m) const final { return law().evaluate(m); }

 private:
  const Law& law() const { return static_cast<const Law&>(*this); }
};

/// Smooth Hunt-Crossley sphere-plane contact of the feet (contact.foot_* keys).
std::shared_ptr<const ContactLaw> footSphereLaw(const ContactConfig& config);
/// Axial crutch-tip law, acting at the bottom of the rubber tip (contact.crutch_* keys).
std::shared_ptr<const ContactLaw> crutchTipLaw(const ContactConfig& config);

}  // namespace crutchgait::gait
