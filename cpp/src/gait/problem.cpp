#include "crutchgait/gait/problem.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "crutchgait/biomech/human_model.hpp"
#include "crutchgait/gait/actuation/mtg.hpp"
#include "crutchgait/gait/constraints.hpp"
#include "crutchgait/gait/guess.hpp"
#include "crutchgait/gait/objective.hpp"
#include "crutchgait/io/closest_name.hpp"
#include "crutchgait/io/model_file.hpp"
#include "crutchgait/multibody.hpp"
#include "crutchgait/user_error.hpp"

namespace crutchgait::gait {

using multibody::MotionType;
using ocp::Bounds;

namespace {

constexpr double kDeg = M_PI / 180.0;

bool isRoot(const multibody::Coordinate& c) {
  return c.name.rfind("pelvis_", 0) == 0;
}

/// Bounds of each coordinate for walking: the model's ranges, the forward translation limited to the stride.
Bounds coordinateBounds(const multibody::Coordinate& c, const GaitConfig& config) {
  if (c.name == "pelvis_tx") return {-0.5, config.gait.stride + 0.5};
  if (c.name == "pelvis_tilt" || c.name == "pelvis_list" || c.name == "pelvis_rotation")
    return {-45 * kDeg, 45 * kDeg};
  return {c.lower, c.upper};
}

double speedMagnitude(const multibody::Coordinate& c) {
  return c.type == MotionType::Rotation ? 3.0 : 1.0;
}

/// A choice value built in C++ outside its table (e.g. cast from a wrong integer) is a user error.
template <class E>
void requireValid(E value, const std::string& key) {
  if (!isValidChoice(value))
    throw UserError("", key, std::to_string(static_cast<int>(value)),
                    "one of the values of its table (" + std::to_string(choicesOf<E>().size()) + " choices)");
}

void requireValidChoices(const GaitConfig& c) {
  requireValid(c.model.sex, "model.sex");
  requireValid(c.model.dimension, "model.dimension");
  requireValid(c.gait.pattern, "gait.pattern");
  requireValid(c.gait.injured_side, "gait.injured_side");
  requireValid(c.gait.periodicity, "gait.periodicity");
  requireValid(c.actuation.type, "actuation.type");
  requireValid(c.weight_bearing.mode, "weight_bearing.mode");
  requireValid(c.contact.grf, "contact.grf");
  requireValid(c.guess.type, "guess.type");
}

VariableLayout layoutFor(const GaitProblem& g, int actuation_states, int actuation_controls) {
  VariableLayout l;
  const int nc = static_cast<int>(g.contacts.contacts.size());
  l.nq = g.model->nq();
  l.q = 0;
  l.qd = l.nq;
  l.grf_state = 2 * l.nq + actuation_states;
  l.states = l.grf_state + nc;
  int u = actuation_controls;
  l.grf_rate = u, u += nc;
  if (g.config.contact.grf == GrfFormulation::Controls) {
    l.grf_x = u, u += nc;
    if (!g.sagittal) l.grf_z = u, u += nc;
  }
  l.residual = u, u += static_cast<int>(g.root.size());
  l.controls = u;
  return l;
}

/// Upper bound of a contact's vertical force: the weight-bearing limits (bounded mode), else 3 BW.
double verticalForceLimit(const GaitProblem& g, const Contact& c) {
  const WeightBearingConfig& wb = g.config.weight_bearing;
  const double wide = 3.0 * g.body_weight;
  if (wb.mode != WeightBearingMode::Bounded || !g.schedule.bearsWeight(c.limb)) return wide;
  if (c.kind == ContactKind::Crutch) return wb.crutch_max * g.body_weight;
  if (c.role == ContactRole::Injured) return wb.injured_foot_max * g.body_weight;
  return wide;
}

void declareKinematicStates(GaitProblem& g, ocp::Phase& phase) {
  const auto& coords = g.model->coordinates();
  auto& mag = g.scaling.variable_magnitudes;
  for (const auto& c : coords) {
    Bounds b = coordinateBounds(c, g.config);
    g.pattern->coordinateBounds(c.name, g.injuredSide(), b);
    std::optional<Bounds> initial, final;
    if (c.name == "pelvis_tx") {
      initial = Bounds::fixed(0.0);
      final = Bounds::fixed(g.config.gait.stride);
    }
    phase.addState(c.name, b, initial, final);
    mag[c.name] = c.name == "pelvis_tx" ? g.config.gait.stride : 1.0;
  }
  for (const auto& c : coords) {
    const double v = c.type == MotionType::Rotation ? 20.0 : 5.0;
    phase.addState(c.name + "_speed", {-v, v});
    mag[c.name + "_speed"] = c.name == "pelvis_tx" ? g.config.gait.speed : speedMagnitude(c);
  }
}

/// The generic variables around the actuation model's: contact forces and their rates, horizontal force
/// controls, pelvis residuals.
void declareVariables(GaitProblem& g, ocp::Phase& phase) {
  VariableDeclarer declare(phase, g.scaling.variable_magnitudes);
  declareKinematicStates(g, phase);
  std::visit([&](const auto& a) { a.declareStates(declare); }, g.actuation);
  for (const Contact& c : g.contacts.contacts)
    declare.state(c.name + "_fy", {-0.05 * g.body_weight, verticalForceLimit(g, c)}, g.body_weight);
  std::visit([&](const auto& a) { a.declareControls(declare); }, g.actuation);
  for (const Contact& c : g.contacts.contacts)
    declare.control(c.name + "_fy_rate", {-200.0 * g.body_weight, 200.0 * g.body_weight},
                    10.0 * g.body_weight);
  for (const auto& [first, axis] : {std::pair{g.layout.grf_x, "_fx"}, std::pair{g.layout.grf_z, "_fz"}})
    if (first)
      for (const Contact& c : g.contacts.contacts)
        declare.control(c.name + axis, {-2.0 * g.body_weight, 2.0 * g.body_weight}, g.body_weight);
  for (int i : g.root) {
    const double bound = g.residualBound(i);
    declare.control(g.model->coordinates()[i].name + "_residual", {-bound, bound}, std::max(bound, 1.0));
  }
  if (static_cast<int>(phase.states().size()) != g.layout.states ||
      static_cast<int>(phase.controls().size()) != g.layout.controls)
    throw std::logic_error("gait problem: the declared variables do not match the layout");
}

void addDynamics(GaitProblem& g, ocp::Phase& phase) {
  const GaitProblem* gp = &g;
  phase.setDynamics([gp](const auto& in, auto& xdot) {
    const VariableLayout& l = gp->layout;
    const int nc = static_cast<int>(gp->contacts.contacts.size());
    xdot.segment(l.q, l.nq) = in.x.segment(l.qd, l.nq);
    std::visit([&](const auto& a) { a.derivatives(in.x, in.u, xdot); }, gp->actuation);
    xdot.segment(l.grf_state, nc) = in.u.segment(l.grf_rate, nc);
  });
}

/// contact.grf = "controls": the inverse dynamics takes the GRF variables (fy state, fx/fz controls), and
/// constraints tie them to the contact laws. The laws' distribution over a contact's spheres is kept; the
/// difference between variables and laws is shared equally by the spheres, at their centres (it is zero at
/// every feasible point).
void useGrfVariables(const GaitProblem& g, const ocp::NodeInput<AD>& in, ContactState<AD>& contact) {
  const VariableLayout& l = g.layout;
  int sphere = 0;
  for (size_t c = 0; c < g.contacts.contacts.size(); ++c) {
    const int k = static_cast<int>(c);
    // Planar models have no lateral force variable: the law's (zero) lateral force stays.
    const multibody::Vector3<AD> variables(in.u[*l.grf_x + k], in.x[l.grf_state + k],
                                           l.grf_z ? in.u[*l.grf_z + k] : contact.resultant[c].z());
    const int spheres = static_cast<int>(g.contacts.contacts[c].spheres.size());
    const multibody::Vector3<AD> share = (variables - contact.resultant[c]) / static_cast<double>(spheres);
    for (int s = 0; s < spheres; ++s, ++sphere) contact.external[sphere].force += share;
    contact.resultant[c] = variables;
  }
}

void addNodeFunction(GaitProblem& g, ocp::Phase& phase) {
  const GaitProblem* gp = &g;
  phase.addNodeFunction([gp](const ocp::NodeInput<AD>& in, ocp::NodeOutput<AD>& out) {
    NodeContext node;
    evaluateNode(*gp, in, node);
    for (const PathConstraintGroup& group : gp->path_groups) {
      OutputSlice rows = out.path.segment(group.first, static_cast<int>(group.rows.size()));
      group.evaluate(node, rows);
    }
    for (size_t k = 0; k < gp->objective_terms.size(); ++k)
      out.integrands[static_cast<int>(k)] = gp->objective_terms[k].integrand(node);
  });
}

void addNodeBounds(GaitProblem& g, ocp::Phase& phase) {
  const GaitProblem* gp = &g;
  phase.setNodeBounds([gp](const ocp::NodeInfo& node, ocp::NodeBounds& b) {
    for (const NodeBoundsRule& rule : gp->node_bounds_rules) rule(node, b);
    if (b.path_lower.size() == 0) return;  // the final node has no path constraints
    for (const PathConstraintGroup& group : gp->path_groups) {
      if (!group.bounds_at) continue;
      const int n = static_cast<int>(group.rows.size());
      PathBoundsSlice slice{b.path_lower.segment(group.first, n), b.path_upper.segment(group.first, n)};
      group.bounds_at(node.s, slice);
    }
  });
}

void declareObjective(GaitProblem& g, ocp::Phase& phase) {
  const double per_distance = 1.0 / g.config.gait.stride;
  for (ObjectiveTerm& term : objectiveTerms(g)) {
    if (term.weight == 0.0) continue;
    phase.declareIntegral(term.name, term.weight * (term.per_distance ? per_distance : 1.0));
    g.objective_terms.push_back(std::move(term));
  }
}

/// The subject's mass: the model's without the crutches.
double bodyMass(const multibody::Model& model) {
  double crutch_mass = 0.0;
  for (const auto& b : model.bodies())
    if (b.name.rfind("crutch", 0) == 0) crutch_mass += b.mass;
  return model.totalMass() - crutch_mass;
}

void measureProblem(GaitProblem& g) {
  const multibody::Model& model = *g.model;
  const double gravity = -model.gravity().y();
  g.system_weight = model.totalMass() * gravity;
  g.body_weight = bodyMass(model) * gravity;
  g.duration = g.config.gait.stride / g.config.gait.speed;
  g.torque_scale = 0.1 * g.body_weight;  // BW x 0.1 m: about 60 N m for 60 kg
  g.sagittal = isSagittal(model);
  for (int i = 0; i < model.nq(); ++i) (isRoot(model.coordinates()[i]) ? g.root : g.actuated).push_back(i);
}

std::vector<std::string> actuatedNames(const ActuationSetup& s) {
  std::vector<std::string> names;
  for (int k = 0; k < s.na(); ++k) names.push_back(s.actuatedName(k));
  return names;
}

ActuationSetup actuationSetupFor(const GaitProblem& g) {
  ActuationSetup s;
  for (const auto& c : g.model->coordinates()) s.coordinates.push_back(c.name);
  s.actuated = g.actuated;
  s.torque_scale = g.torque_scale;
  s.activation_dynamics = g.config.actuation.activation_dynamics;
  if (g.config.actuation.type == Actuation::Mtg) {
    s.mtg = mtgPairsFor(g.config, *g.model, g.actuated, g.body_weight / -g.model->gravity().y());
  } else {
    s.passive = passiveJointsFor(g.config, actuatedNames(s));
    s.torque_bounds = idealTorqueBounds(g.config, *g.model);
  }
  return s;
}

}  // namespace

void GaitProblem::addPathGroup(PathConstraintGroup group) {
  ocp::Phase& phase = ocp.phase(0);
  group.first = static_cast<int>(phase.pathConstraints().size());
  for (const PathConstraintRow& row : group.rows) {
    phase.declarePathConstraint(row.name, row.bounds);
    if (row.magnitude > 0.0) scaling.constraint_magnitudes[row.name] = row.magnitude;
  }
  path_groups.push_back(std::move(group));
}

double GaitProblem::residualBound(int coordinate) const {
  return config.actuation.residualBound(model->coordinates()[coordinate].type == MotionType::Translation);
}

std::string resolveConfigPath(const std::string& file, const std::string& base_dir) {
  const std::filesystem::path p(file);
  return p.is_absolute() ? file : (std::filesystem::path(base_dir) / p).string();
}

std::vector<int> actuatedCoordinates(const multibody::Model& model) {
  std::vector<int> out;
  for (int i = 0; i < model.nq(); ++i)
    if (!isRoot(model.coordinates()[i])) out.push_back(i);
  return out;
}

std::vector<Bounds> idealTorqueBounds(const GaitConfig& config, const multibody::Model& model) {
  const std::vector<int> actuated = actuatedCoordinates(model);
  std::vector<std::string> names;
  for (int i : actuated) names.push_back(model.coordinates()[i].name);
  for (const auto& [name, bound] : config.actuation.joint_max_torque)
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      const auto closest = io::closestName(name, names);
      throw UserError("", "actuation.joint_max_torque." + name, "'" + name + "'",
                      "an actuated coordinate of this model such as '" + names.front() + "'" +
                          (closest ? " (did you mean '" + *closest + "'?)" : ""));
    }
  // The weakness of a direction is that of the MTG generator that would drive it (the MTG sets are read
  // only for a weakened patient: a model file's run without weakness needs none).
  std::vector<biomech::MtgPair> pairs;
  if (!config.actuation.weakness.empty()) pairs = mtgPairsFor(config, model, actuated, bodyMass(model));
  std::vector<Bounds> bounds;
  for (size_t k = 0; k < actuated.size(); ++k) {
    const auto own = config.actuation.joint_max_torque.find(names[k]);
    const double bound =
        own == config.actuation.joint_max_torque.end() ? config.actuation.max_torque : own->second;
    const double positive = pairs.empty() ? 1.0 : pairs[k].positive.strength_scale;
    const double negative = pairs.empty() ? 1.0 : pairs[k].negative.strength_scale;
    bounds.push_back({-bound * negative, bound * positive});
  }
  return bounds;
}

std::vector<double> actuatedTorqueBounds(const GaitConfig& config, const multibody::Model& model) {
  const std::vector<int> actuated = actuatedCoordinates(model);
  std::vector<double> bounds;
  if (config.actuation.type != Actuation::Mtg) {
    for (const Bounds& b : idealTorqueBounds(config, model)) bounds.push_back(std::max(-b.lower, b.upper));
    return bounds;
  }
  for (const biomech::MtgPair& pair : mtgPairsFor(config, model, actuated, bodyMass(model)))
    bounds.push_back(std::max(pair.positive.tau_max * pair.positive.strength_scale,
                              pair.negative.tau_max * pair.negative.strength_scale));
  return bounds;
}

multibody::ModelSpec modelSpecFor(const GaitConfig& config, const std::string& base_dir) {
  if (!config.model.file.empty()) return io::readModelFile(resolveConfigPath(config.model.file, base_dir));
  biomech::Subject subject;
  if (config.model.subject == "custom") {
    subject = {"custom_" + std::to_string(static_cast<int>(std::round(config.model.height * 100))) + "cm_" +
                   std::to_string(static_cast<int>(std::round(config.model.mass))) + "kg",
               config.model.height, config.model.mass, config.model.sex};
  } else {
    subject = biomech::referenceSubject(config.model.subject);
  }
  biomech::CrutchOptions crutch;
  crutch.length_m = config.model.crutch_length;
  crutch.mass_kg = config.model.crutch_mass;
  return biomech::buildHumanModelSpec(subject, config.model.dimension, crutch);
}

double subjectHeight(const ModelConfig& m) {
  if (!m.file.empty()) return 0.0;
  if (m.subject == "custom") return m.height;
  return biomech::referenceSubject(m.subject).height_m;
}

transcription::Mesh scheduleMesh(const std::vector<double>& schedule_edges, int intervals, int degree) {
  std::vector<double> edges = schedule_edges;
  edges.insert(edges.begin(), 0.0);
  edges.push_back(1.0);
  const int segments = static_cast<int>(edges.size()) - 1;
  if (intervals < segments)
    throw UserError(
        "", "mesh.intervals", std::to_string(intervals),
        "at least the " + std::to_string(segments) + " segments of the pattern's contact schedule");
  // Largest-remainder apportionment of the intervals to the segments, at least one each.
  std::vector<int> count(segments, 1);
  int left = intervals - segments;
  std::vector<double> want(segments);
  for (int k = 0; k < segments; ++k) want[k] = (edges[k + 1] - edges[k]) * intervals - 1.0;
  for (; left > 0; --left) {
    int best = 0;
    for (int k = 1; k < segments; ++k)
      if (want[k] - count[k] > want[best] - count[best]) best = k;
    ++count[best];
  }
  std::vector<double> breaks = {0.0};
  for (int k = 0; k < segments; ++k)
    for (int i = 1; i <= count[k]; ++i) breaks.push_back(edges[k] + (edges[k + 1] - edges[k]) * i / count[k]);
  breaks.back() = 1.0;
  return transcription::Mesh::fromBreaks(breaks, degree);
}

void evaluateNode(const GaitProblem& g, const ocp::NodeInput<AD>& in, NodeContext& n,
                  const NodeEvaluation& how) {
  const multibody::Model& model = *g.model;
  const VariableLayout& l = g.layout;
  n.in = &in;
  n.q = in.x.segment(l.q, l.nq);
  n.qd = in.x.segment(l.qd, l.nq);
  n.qdd = how.accelerations
              ? *how.accelerations
              : std::visit([&](const auto& a) { return VectorAD(a.accelerations(in.x, in.u)); }, g.actuation);
  multibody::Data<AD>& data = n.data.emplace(model);
  multibody::forwardKinematics<AD>(model, data, n.q, n.qd, VectorAD::Zero(l.nq));
  evaluateContacts(model, data, g.contacts, n.contact);
  n.law_resultant = n.contact.resultant;
  if (l.grf_x && !how.contact_laws) useGrfVariables(g, in, n.contact);
  n.tau_id = multibody::inverseDynamics<AD>(model, data, n.q, n.qd, n.qdd, n.contact.external);
  const int na = static_cast<int>(g.actuated.size());
  n.joint_torque.resize(na);
  n.active_torque.resize(na);
  std::visit(
      [&](const auto& a) {
        for (int k = 0; k < na; ++k) {
          n.joint_torque[k] = a.torque(in.x, in.u, n.q, n.qd, k);
          n.active_torque[k] = a.activeTorque(in.x, in.u, n.q, n.qd, k);
        }
      },
      g.actuation);
}

std::unique_ptr<GaitProblem> buildGaitProblem(const GaitConfig& config, const std::string& base_dir) {
  requireValidChoices(config);
  auto owned = std::make_unique<GaitProblem>();
  GaitProblem& g = *owned;
  g.config = config;
  g.pattern = &patternOf(config.gait.pattern);
  g.model = std::make_shared<const multibody::Model>(modelSpecFor(config, base_dir));
  g.contacts = contactSetFor(*g.model, config.gait.injured_side, config.contact);
  g.schedule = g.pattern->schedule(config.gait.injured_side);
  measureProblem(g);
  g.actuation = makeActuation(config.actuation.type, actuationSetupFor(g));

  ocp::Phase& phase = g.ocp.addPhase("cycle");
  phase.setInitialTime(Bounds::fixed(0.0));
  phase.setFinalTime(Bounds::fixed(g.duration));
  g.layout =
      std::visit([&](const auto& a) { return layoutFor(g, a.stateCount(), a.controlCount()); }, g.actuation);
  declareVariables(g, phase);
  addDynamics(g, phase);
  addGenericConstraints(g);
  addPeriodicity(g);
  g.pattern->addConstraints(g);
  declareObjective(g, phase);
  addNodeFunction(g, phase);
  addNodeBounds(g, phase);
  g.mesh =
      scheduleMesh(g.schedule.edges(g.pattern->meshWindows()), config.mesh.intervals, config.mesh.degree);
  g.guess = initialGuess(g, base_dir);
  g.warm_start = initialIterate(g, base_dir);
  return owned;
}

}  // namespace crutchgait::gait
