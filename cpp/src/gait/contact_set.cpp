#include "crutchgait/gait/contact_set.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "crutchgait/biomech/foot_contact.hpp"
#include "crutchgait/multibody.hpp"
#include "crutchgait/user_error.hpp"

namespace crutchgait::gait {

int ContactSet::sphereCount() const {
  int n = 0;
  for (const Contact& c : contacts) n += static_cast<int>(c.spheres.size());
  return n;
}

int ContactSet::firstSphere(int c) const {
  int first = 0;
  for (int k = 0; k < c; ++k) first += static_cast<int>(contacts[k].spheres.size());
  return first;
}

std::vector<int> ContactSet::sphereOwners() const {
  std::vector<int> out;
  for (size_t c = 0; c < contacts.size(); ++c)
    for (size_t k = 0; k < contacts[c].spheres.size(); ++k) out.push_back(static_cast<int>(c));
  return out;
}

int ContactSet::index(const std::string& name) const {
  std::string valid;
  for (size_t i = 0; i < contacts.size(); ++i) {
    if (contacts[i].name == name) return static_cast<int>(i);
    valid += (i ? ", " : "") + contacts[i].name;
  }
  throw std::logic_error("no contact named '" + name + "' (contacts: " + valid + ")");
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

ContactSet contactSetFor(const multibody::Model& model, Side injured_side, const ContactConfig& config) {
  ContactSet set;
  const std::shared_ptr<const ContactLaw> foot_law = footSphereLaw(config);
  const std::shared_ptr<const ContactLaw> crutch_law = crutchTipLaw(config);
  for (Side side : {Side::Right, Side::Left}) {
    const std::string s = suffix(side);
    Contact foot{limbName(footOf(side)),
                 ContactKind::Foot,
                 side,
                 side == injured_side ? ContactRole::Injured : ContactRole::Healthy,
                 footOf(side),
                 spheresOn(model, {"calcn" + s, "toes" + s}),
                 -1,
                 foot_law};
    if (foot.spheres.empty())
      throw UserError::problem(model.name(), "contact spheres",
                               "no points with a radius on calcn" + s + " or toes" + s);
    set.contacts.push_back(foot);
  }
  for (Side side : {Side::Right, Side::Left}) {
    const std::string s = suffix(side);
    const int tip = model.pointIndex("crutch_tip" + s);
    const multibody::PointSpec& p = model.points()[tip];
    set.contacts.push_back({limbName(crutchOf(side)),
                            ContactKind::Crutch,
                            side,
                            ContactRole::Crutch,
                            crutchOf(side),
                            {{tip, model.bodyIndex(p.body), p.location, p.radius}},
                            model.pointIndex("crutch_axis" + s),
                            crutch_law});
  }
  return set;
}

namespace {

/// Reduces the spheres of a contact on `body` (any body when body < 0).
ContactWrench reducedWrench(const ContactSet& set, int contact, int body, const ContactState<double>& state) {
  std::vector<biomech::SphereContactForce<double>> spheres;
  const int first = set.firstSphere(contact);
  for (size_t k = 0; k < set.contacts[contact].spheres.size(); ++k) {
    if (body >= 0 && set.contacts[contact].spheres[k].body != body) continue;
    biomech::SphereContactForce<double> f;
    f.force = state.external[first + k].force;
    f.point = state.application[first + k];
    f.normal_force = f.force.y();
    spheres.push_back(f);
  }
  const auto wrench = biomech::footWrench<double>(spheres, Eigen::Vector3d::Zero());
  const Eigen::Vector3d force = wrench.wrench.head<3>(), moment = wrench.wrench.tail<3>();
  const Eigen::Vector3d& cop = wrench.centre_of_pressure;
  return {force, cop, moment - cop.cross(force)};
}

}  // namespace

ContactWrench contactWrench(const ContactSet& set, int contact, const ContactState<double>& state) {
  return reducedWrench(set, contact, -1, state);
}

ContactWrench contactWrenchOnBody(const ContactSet& set, int contact, int body,
                                  const ContactState<double>& state) {
  return reducedWrench(set, contact, body, state);
}

std::vector<int> contactBodies(const Contact& contact) {
  std::vector<int> bodies;
  for (const ContactSphere& s : contact.spheres)
    if (std::find(bodies.begin(), bodies.end(), s.body) == bodies.end()) bodies.push_back(s.body);
  return bodies;
}

}  // namespace crutchgait::gait
