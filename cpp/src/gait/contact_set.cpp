#include "crutchgait/gait/contact_set.hpp"

#include <cmath>
#include <stdexcept>

#include "crutchgait/multibody.hpp"

namespace crutchgait::gait {

int ContactSet::sphereCount() const {
  int n = 0;
  for (const Contact& c : contacts) n += static_cast<int>(c.spheres.size());
  return n;
}

int ContactSet::index(const std::string& name) const {
  std::string valid;
  for (size_t i = 0; i < contacts.size(); ++i) {
    if (contacts[i].name == name) return static_cast<int>(i);
    valid += (i ? ", " : "") + contacts[i].name;
  }
  throw std::invalid_argument("no contact named '" + name + "' (contacts: " + valid + ")");
}

namespace {

std::vector<ContactSphere> spheresOn(const multibody::Model& model, const std::vector<std::string>& bodies) {
  std::vector<ContactSphere> out;
  for (int p = 0; p < static_cast<int>(model.points().size()); ++p) {
    const multibody::PointSpec& point = model.points()[p];
    if (point.radius <= 0.0) continue;
    for (const std::string& body : bodies)
      if (point.body == body) out.push_back({p, model.bodyIndex(body), point.location, point.radius});
  }
  return out;
}

}  // namespace

bool isSagittal(const multibody::Model& model) {
  multibody::Data<double> data(model);
  const Eigen::VectorXd q = model.defaultConfiguration();
  for (int i = 0; i < model.nq(); ++i) {
    const Eigen::VectorXd unit = Eigen::VectorXd::Unit(model.nq(), i);  // velocity = column i of J
    multibody::forwardKinematics<double>(model, data, q, unit, Eigen::VectorXd::Zero(model.nq()));
    for (int p = 0; p < static_cast<int>(model.points().size()); ++p)
      if (std::abs(multibody::pointVelocity<double>(model, data, p).z()) > 1e-12) return false;
  }
  return true;
}

ContactSet contactSetFor(const multibody::Model& model, const std::string& injured_side,
                         const ContactConfig& config) {
  ContactSet set;
  set.foot.stiffness = config.foot_stiffness;
  set.foot.dissipation = config.foot_dissipation;
  set.foot.static_friction = config.foot_friction;
  set.foot.dynamic_friction = config.foot_friction;
  set.foot.transition_velocity = config.foot_friction_transition;
  set.crutch.stiffness = config.crutch_stiffness;
  set.crutch.damping = config.crutch_damping;
  for (const char* suffix : {"r", "l"}) {
    const std::string s = suffix;
    const std::string side = s == "r" ? "right" : "left";
    Contact foot{"foot_" + s,
                 "foot",
                 side,
                 side == injured_side ? "injured" : "healthy",
                 side == injured_side ? ContactGroup::InjuredFoot : ContactGroup::HealthyFoot,
                 spheresOn(model, {"calcn_" + s, "toes_" + s}),
                 -1};
    if (foot.spheres.empty())
      throw std::invalid_argument("model '" + model.name() +
                                  "': no contact spheres (points with a radius) on calcn_" + s + " or toes_" +
                                  s);
    set.contacts.push_back(foot);
  }
  for (const char* suffix : {"r", "l"}) {
    const std::string s = suffix;
    const int tip = model.pointIndex("crutch_tip_" + s);
    const multibody::PointSpec& p = model.points()[tip];
    Contact crutch{"crutch_" + s,
                   "crutch",
                   s == "r" ? "right" : "left",
                   "crutch",
                   ContactGroup::Crutches,
                   {{tip, model.bodyIndex(p.body), p.location, p.radius}},
                   model.pointIndex("crutch_axis_" + s)};
    set.contacts.push_back(crutch);
  }
  return set;
}

}  // namespace crutchgait::gait
