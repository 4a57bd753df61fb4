#include "crutchgait/gait/constraints.hpp"

#include <algorithm>
#include <cmath>

#include "crutchgait/gait/limb_advance.hpp"
#include "crutchgait/multibody.hpp"

namespace crutchgait::gait {

using ocp::Bounds;

namespace {

constexpr double kDeg = M_PI / 180.0;

PathConstraintGroup dynamicsGroup(const GaitProblem& g) {
  PathConstraintGroup group;
  for (int i : g.actuated)
    group.rows.push_back({"dynamics_" + g.model->coordinates()[i].name, Bounds::fixed(0.0), g.torque_scale});
  const GaitProblem* gp = &g;
  group.evaluate = [gp](const NodeContext& n, OutputSlice& out) {
    for (int k = 0; k < out.size(); ++k) out[k] = n.tau_id[gp->actuated[k]] - n.joint_torque[k];
  };
  return group;
}

/// tau_ID(root) = residual control: the residual penalty is then a convex function of the controls, and the
/// stiff dependence of tau_ID on the contact penetration sits in a constraint. Penalizing tau_ID(root)
/// directly, (r/5)^2 with dr/dy ~ 3e4 N/m, made Ipopt regularize at every iteration and creep (no
/// convergence in 300 iterations at 20 intervals).
PathConstraintGroup residualGroup(const GaitProblem& g) {
  PathConstraintGroup group;
  for (int i : g.root)
    group.rows.push_back({"residual_" + g.model->coordinates()[i].name, Bounds::fixed(0.0),
                          std::max(g.residualBound(i), 1.0)});
  const GaitProblem* gp = &g;
  group.evaluate = [gp](const NodeContext& n, OutputSlice& out) {
    for (int k = 0; k < out.size(); ++k) out[k] = n.tau_id[gp->root[k]] - n.u()[gp->layout.residual + k];
  };
  return group;
}

/// The vertical force states equal the contact laws' vertical forces.
PathConstraintGroup verticalForceGroup(const GaitProblem& g) {
  PathConstraintGroup group;
  for (const Contact& c : g.contacts.contacts)
    group.rows.push_back({"grf_" + c.name, Bounds::fixed(0.0), g.body_weight});
  const GaitProblem* gp = &g;
  group.evaluate = [gp](const NodeContext& n, OutputSlice& out) {
    for (int c = 0; c < out.size(); ++c) out[c] = n.x()[gp->layout.grf_state + c] - n.law_resultant[c].y();
  };
  return group;
}

/// contact.grf = "controls": the horizontal force controls equal the contact laws' (x, then z unless planar).
PathConstraintGroup horizontalForceGroup(const GaitProblem& g) {
  PathConstraintGroup group;
  const VariableLayout& l = g.layout;
  for (const auto& [first, axis] : {std::pair{l.grf_x, "_x_"}, std::pair{l.grf_z, "_z_"}})
    if (first)
      for (const Contact& c : g.contacts.contacts)
        group.rows.push_back({std::string("grf") + axis + c.name, Bounds::fixed(0.0), g.body_weight});
  const GaitProblem* gp = &g;
  group.evaluate = [gp](const NodeContext& n, OutputSlice& out) {
    const VariableLayout& l = gp->layout;
    const int nc = static_cast<int>(gp->contacts.contacts.size());
    for (int c = 0; c < nc; ++c) {
      out[c] = n.u()[*l.grf_x + c] - n.law_resultant[c].x();
      if (l.grf_z) out[nc + c] = n.u()[*l.grf_z + c] - n.law_resultant[c].z();
    }
  };
  return group;
}

/// The spheres with a clearance constraint (global sphere indices). Duplicates are left out: identical
/// constraints violate the constraint qualification and make Ipopt regularize. In a sagittal model the
/// medial and lateral spheres of a foot coincide, and a crutch paired with the other is its mirror image.
std::vector<int> constrainedSpheres(const GaitProblem& g) {
  const std::vector<int> owner = g.contacts.sphereOwners();
  const bool mirrored_crutches = g.sagittal && g.schedule.crutchesPaired();
  std::vector<int> kept;
  for (int sphere = 0; sphere < static_cast<int>(owner.size()); ++sphere) {
    const Contact& c = g.contacts.contacts[owner[sphere]];
    const ContactSphere& s = c.spheres[sphere - g.contacts.firstSphere(owner[sphere])];
    if (mirrored_crutches && c.limb == Limb::LeftCrutch) continue;
    const bool duplicate = g.sagittal && std::any_of(kept.begin(), kept.end(), [&](int other) {
                             const Contact& oc = g.contacts.contacts[owner[other]];
                             const ContactSphere& o =
                                 oc.spheres[other - g.contacts.firstSphere(owner[other])];
                             return o.body == s.body && o.radius == s.radius &&
                                    (o.location - s.location).template head<2>().norm() < 1e-9;
                           });
    if (!duplicate) kept.push_back(sphere);
  }
  return kept;
}

/// Height of every kept sphere's lowest point; at least kSwingClearance while its contact swings.
PathConstraintGroup clearanceGroup(const GaitProblem& g, const std::vector<int>& spheres) {
  PathConstraintGroup group;
  const std::vector<int> owner = g.contacts.sphereOwners();
  std::vector<Limb> limbs;
  for (int sphere : spheres) {
    const Contact& c = g.contacts.contacts[owner[sphere]];
    const ContactSphere& s = c.spheres[sphere - g.contacts.firstSphere(owner[sphere])];
    group.rows.push_back({"clearance_" + g.model->points()[s.point].name, Bounds::free(), 0.05});
    limbs.push_back(c.limb);
  }
  group.evaluate = [spheres](const NodeContext& n, OutputSlice& out) {
    for (int k = 0; k < out.size(); ++k) out[k] = n.contact.clearance[spheres[k]];
  };
  const GaitProblem* gp = &g;
  group.bounds_at = [gp, limbs](double s, PathBoundsSlice& b) {
    for (size_t k = 0; k < limbs.size(); ++k)
      if (gp->schedule.inSwing(limbs[k], s)) b.lower[static_cast<int>(k)] = kSwingClearance;
  };
  return group;
}

/// The crutch tips' contact points do not slide while the crutch is in stance (x, and z unless sagittal).
PathConstraintGroup tipSlipGroup(const GaitProblem& g, const std::vector<int>& spheres) {
  PathConstraintGroup group;
  const std::vector<int> owner = g.contacts.sphereOwners();
  std::vector<int> tips;
  std::vector<Limb> limbs;
  const int per_tip = g.sagittal ? 1 : 2;
  for (int sphere : spheres) {
    const Contact& c = g.contacts.contacts[owner[sphere]];
    if (c.kind != ContactKind::Crutch) continue;
    tips.push_back(sphere);
    for (int k = 0; k < per_tip; ++k) {
      group.rows.push_back({std::string("tip_slip_") + (k == 0 ? "x_" : "z_") + c.name, Bounds::free(), 0.1});
      limbs.push_back(c.limb);
    }
  }
  group.evaluate = [tips, per_tip](const NodeContext& n, OutputSlice& out) {
    int row = 0;
    for (int sphere : tips) {
      out[row++] = n.contact.contact_point_velocity[sphere].x();
      if (per_tip == 2) out[row++] = n.contact.contact_point_velocity[sphere].z();
    }
  };
  const GaitProblem* gp = &g;
  group.bounds_at = [gp, limbs](double s, PathBoundsSlice& b) {
    for (size_t k = 0; k < limbs.size(); ++k)
      if (!gp->schedule.inSwing(limbs[k], s))
        b.lower[static_cast<int>(k)] = b.upper[static_cast<int>(k)] = 0.0;
  };
  return group;
}

/// Crutches that swing together move symmetrically: in a sagittal model both arms alike (without this one
/// crutch takes ~1 BW and the other ~0.1 BW), else the tips side by side at the same height.
PathConstraintGroup pairedCrutchGroup(const GaitProblem& g) {
  PathConstraintGroup group;
  const multibody::Model& model = *g.model;
  if (g.sagittal) {
    std::vector<std::pair<int, int>> joints;
    for (const char* joint : {"arm_flex", "elbow_flex"}) {
      group.rows.push_back({std::string("crutch_symmetry_") + joint, Bounds::fixed(0.0)});
      joints.push_back({model.coordinateIndex(std::string(joint) + "_r"),
                        model.coordinateIndex(std::string(joint) + "_l")});
    }
    group.evaluate = [joints](const NodeContext& n, OutputSlice& out) {
      for (int k = 0; k < out.size(); ++k) out[k] = n.q[joints[k].first] - n.q[joints[k].second];
    };
    return group;
  }
  group.rows.push_back({"crutch_symmetry_x", {-0.05, 0.05}});
  group.rows.push_back({"crutch_symmetry_y", {-0.02, 0.02}});
  const int right = g.contacts.firstSphere(static_cast<int>(Limb::RightCrutch));
  const int left = g.contacts.firstSphere(static_cast<int>(Limb::LeftCrutch));
  group.evaluate = [right, left](const NodeContext& n, OutputSlice& out) {
    out[0] = n.contact.application[right].x() - n.contact.application[left].x();
    out[1] = n.contact.clearance[right] - n.contact.clearance[left];
  };
  return group;
}

/// Models with lateral motion: each crutch tip 0.2-0.4 m beside the body midline, the pelvis' lateral
/// position (3D) or z = 0 (2.5D: no lateral pelvis motion).
PathConstraintGroup crutchLateralGroup(const GaitProblem& g) {
  PathConstraintGroup group;
  group.rows.push_back({"crutch_lateral_r", {0.2, 0.4}});
  group.rows.push_back({"crutch_lateral_l", {0.2, 0.4}});
  const int right = g.contacts.firstSphere(static_cast<int>(Limb::RightCrutch));
  const int left = g.contacts.firstSphere(static_cast<int>(Limb::LeftCrutch));
  const int pelvis_z = g.model->hasCoordinate("pelvis_tz") ? g.model->coordinateIndex("pelvis_tz") : -1;
  group.evaluate = [right, left, pelvis_z](const NodeContext& n, OutputSlice& out) {
    const AD midline = pelvis_z >= 0 ? n.q[pelvis_z] : AD(0);
    out[0] = n.contact.application[right].z() - midline;
    out[1] = midline - n.contact.application[left].z();
  };
  return group;
}

}  // namespace

void addGenericConstraints(GaitProblem& g) {
  g.addPathGroup(dynamicsGroup(g));
  g.addPathGroup(residualGroup(g));
  g.addPathGroup(verticalForceGroup(g));
  if (g.layout.grf_x) g.addPathGroup(horizontalForceGroup(g));
  const std::vector<int> spheres = constrainedSpheres(g);
  g.addPathGroup(clearanceGroup(g, spheres));
  g.addPathGroup(tipSlipGroup(g, spheres));
  if (g.schedule.crutchesPaired()) g.addPathGroup(pairedCrutchGroup(g));
  if (!g.sagittal) g.addPathGroup(crutchLateralGroup(g));
}

namespace {

/// Every foot and crutch tip advances one stride forward (and none sideways unless the model is planar):
/// with relaxed periodicity the joints close the cycle only within a tolerance, so this is not implied.
void addStrideAdvance(GaitProblem& g) {
  std::vector<std::string> names;
  std::vector<Bounds> bounds;
  for (const Contact& c : g.contacts.contacts) {
    names.push_back("stride_advance_" + c.name);
    bounds.push_back(Bounds::fixed(g.config.gait.stride));
    if (g.sagittal) continue;
    names.push_back("lateral_advance_" + c.name);
    bounds.push_back(Bounds::fixed(0.0));
  }
  const GaitProblem* gp = &g;
  g.ocp.addBoundaryConstraints(names, bounds, [gp](const auto& in, auto& c) {
    using Vec = std::decay_t<decltype(in.phase(0).x0)>;
    const int nq = gp->layout.nq;
    const Vec q0 = in.phase(0).x0.segment(gp->layout.q, nq), qf = in.phase(0).xf.segment(gp->layout.q, nq);
    const auto advances = limbAdvances(*gp->model, gp->contacts, q0, qf);
    int row = 0;
    for (const auto& d : advances) {
      c[row++] = d.x();
      if (!gp->sagittal) c[row++] = d.z();
    }
  });
}

}  // namespace

void addPeriodicity(GaitProblem& g) {
  const ocp::Phase& phase = g.ocp.phase(0);
  const bool relaxed = g.config.gait.periodicity == Periodicity::Relaxed;
  const double tol = g.config.gait.relaxed_tolerance_deg * kDeg;
  std::vector<std::string> names;
  std::vector<Bounds> bounds;
  std::vector<int> states;
  for (int j = 0; j < static_cast<int>(phase.states().size()); ++j) {
    const std::string& name = phase.states()[j].name;
    if (name == "pelvis_tx") continue;
    const bool joint = j < g.layout.nq && std::find(g.root.begin(), g.root.end(), j) == g.root.end();
    if (relaxed && !joint) continue;
    names.push_back("periodic_" + name);
    bounds.push_back(relaxed ? Bounds{-tol, tol} : Bounds::fixed(0.0));
    states.push_back(j);
  }
  g.ocp.addBoundaryConstraints(names, bounds, [states](const auto& in, auto& c) {
    for (size_t k = 0; k < states.size(); ++k)
      c[static_cast<int>(k)] = in.phase(0).xf[states[k]] - in.phase(0).x0[states[k]];
  });
  if (relaxed) addStrideAdvance(g);
}

}  // namespace crutchgait::gait
