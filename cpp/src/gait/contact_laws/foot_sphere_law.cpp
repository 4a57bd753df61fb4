// The foot spheres: smooth Hunt-Crossley contact with the ground (Falisse et al. 2019; biomech/foot_contact).
#include "crutchgait/biomech/foot_contact.hpp"
#include "crutchgait/gait/contact_law.hpp"

namespace crutchgait::gait {

namespace {

class FootSphereLaw final : public ContactLawOf<FootSphereLaw> {
 public:
  explicit FootSphereLaw(const ContactConfig& config) {
    parameters_.stiffness = config.foot_stiffness;
    parameters_.dissipation = config.foot_dissipation;
    parameters_.static_friction = config.foot_friction;
    parameters_.dynamic_friction = config.foot_friction;
    parameters_.transition_velocity = config.foot_friction_transition;
  }

  /// Bisection on the law's normal force (monotonic in the depth) over [0, 5 cm].
  double penetrationForLoad(const std::vector<ContactSphere>& spheres, double load) const override {
    auto force = [&](double depth) {
      double total = 0.0;
      for (const ContactSphere& sphere : spheres) {
        const Eigen::Vector3d centre(0.0, sphere.radius - depth, 0.0);
        total +=
            biomech::sphereContactForce<double>(parameters_, centre, Eigen::Vector3d::Zero(), sphere.radius)
                .normal_force;
      }
      return total;
    };
    double low = 0.0, high = 0.05;
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (low + high);
      (force(mid) < load ? low : high) = mid;
    }
    return 0.5 * (low + high);
  }

  template <class S>
  SphereLoad<S> evaluate(const SphereMotion<S>& m) const {
    const auto f = biomech::sphereContactForce<S>(parameters_, m.centre, m.centre_velocity,
                                                  m.angular_velocity, m.radius);
    return {f.force, f.point};
  }

 private:
  biomech::SphereContactParameters parameters_;
};

}  // namespace

std::shared_ptr<const ContactLaw> footSphereLaw(const ContactConfig& config) {
  return std::make_shared<FootSphereLaw>(config);
}

}  // namespace crutchgait::gait
