// The crutch tip: a force along the crutch axis following the tip's penetration and its rate, never pulling
// (biomech/crutch_contact), acting at the bottom of the rubber tip.
#include <algorithm>
#include <cmath>

#include "crutchgait/biomech/crutch_contact.hpp"
#include "crutchgait/gait/contact_law.hpp"

namespace crutchgait::gait {

namespace {

class CrutchTipLaw final : public ContactLawOf<CrutchTipLaw> {
 public:
  explicit CrutchTipLaw(const ContactConfig& config) {
    parameters_.stiffness = config.crutch_stiffness;
    parameters_.damping = config.crutch_damping;
  }
  bool usesAxis() const override { return true; }

  /// A vertical crutch at rest: k delta^1.5 = load.
  double penetrationForLoad(const std::vector<ContactSphere>&, double load) const override {
    return std::pow(std::max(load, 0.0) / parameters_.stiffness, 2.0 / 3.0);
  }

  template <class S>
  SphereLoad<S> evaluate(const SphereMotion<S>& m) const {
    using multibody::Vector3;
    const Vector3<S> down = Vector3<S>(S(0), S(-m.radius), S(0));
    const Vector3<S> bottom = m.centre + down;
    // Penetration from the bottom of the tip, direction along the crutch axis (tip centre -> axis point):
    // shifting the axis point by the same offset keeps the law's direction on the shaft.
    const Vector3<S> axis_point = m.axis_point + down;
    const auto f = biomech::crutchContactForce<S>(
        parameters_, bottom, m.centre_velocity + m.angular_velocity.cross(down), axis_point);
    return {f.force, bottom};
  }

 private:
  biomech::CrutchContactParameters parameters_;
};

}  // namespace

std::shared_ptr<const ContactLaw> crutchTipLaw(const ContactConfig& config) {
  return std::make_shared<CrutchTipLaw>(config);
}

}  // namespace crutchgait::gait
