#include "crutchgait/run/config_file.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "crutchgait/biomech/human_model.hpp"
#include "crutchgait/gait/pattern.hpp"
#include "crutchgait/gait/problem.hpp"
#include "crutchgait/io/closest_name.hpp"
#include "crutchgait/io/xml_text.hpp"
#include "crutchgait/user_file.hpp"
#include "toml_merge.hpp"

namespace crutchgait::run {

using gait::GaitConfig;
using io::closestName;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// TOML text of a number that reads back to the same double (shortest round-trip form), always a float.
std::string number(double v) {
  std::string out = io::detail::number(v);
  if (out.find_first_of(".eEin") == std::string::npos) out += ".0";  // "inf"/"nan" are TOML floats
  return out;
}

std::string quoted(const std::string& s) {
  std::ostringstream out;
  out << toml::value<std::string>(s);
  return out.str();
}

/// A TOML key: bare when it may be (letters, digits, '_' and '-'), else quoted ("knee_angle_r:extension").
std::string tomlKey(const std::string& key) {
  const bool bare = !key.empty() && std::all_of(key.begin(), key.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
  });
  return bare ? key : quoted(key);
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + ("'" + items[i] + "'");
  return out;
}

std::string describe(const toml::node& node) {
  if (node.is_table()) return "a table";
  if (node.is_array()) return "an array";
  std::ostringstream s;
  node.visit([&s](const auto& value) { s << value; });
  return s.str();
}

/// A key of the format: how to read it into the config, how to write it back, and its documentation.
struct Field {
  std::string path;
  std::string type;
  std::string expected;
  std::string doc;
  std::function<void(const toml::node&, GaitConfig&, const std::string& file)> read;
  std::function<std::string(const GaitConfig&)> write;  ///< the TOML value
};

[[noreturn]] void wrongType(const std::string& file, const std::string& path, const std::string& wanted,
                            const toml::node& node) {
  throw UserError(file, path, describe(node), wanted);
}

std::string rangeText(double lo, double hi, bool lo_open) {
  if (hi == kInf) return std::string(lo_open ? "> " : ">= ") + number(lo);
  return std::string(lo_open ? "in (" : "in [") + number(lo) + ", " + number(hi) + "]";
}

template <class Access>
Field numberField(std::string path, Access ref, double lo, double hi, bool lo_open, std::string doc) {
  const std::string expected = "a number " + rangeText(lo, hi, lo_open);
  return {path,
          "number",
          expected,
          doc,
          [=](const toml::node& node, GaitConfig& c, const std::string& file) {
            if (!node.is_number()) wrongType(file, path, "a number", node);
            const double v = node.value<double>().value();
            if (!std::isfinite(v) || v < lo || v > hi || (lo_open && v == lo))
              throw UserError(file, path, number(v), expected);
            ref(c) = v;
          },
          [=](const GaitConfig& c) { return number(ref(c)); }};
}

template <class Access>
Field integerField(std::string path, Access ref, int lo, int hi, std::string doc) {
  const std::string expected = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return {path,
          "integer",
          expected,
          doc,
          [=](const toml::node& node, GaitConfig& c, const std::string& file) {
            if (!node.is_integer()) wrongType(file, path, "an integer", node);
            const int64_t v = node.value<int64_t>().value();
            if (v < lo || v > hi) throw UserError(file, path, std::to_string(v), expected);
            ref(c) = static_cast<int>(v);
          },
          [=](const GaitConfig& c) { return std::to_string(ref(c)); }};
}

template <class Access>
Field booleanField(std::string path, Access ref, std::string doc) {
  return {path,
          "boolean",
          "true or false",
          doc,
          [=](const toml::node& node, GaitConfig& c, const std::string& file) {
            if (!node.is_boolean()) wrongType(file, path, "true or false", node);
            ref(c) = node.value<bool>().value();
          },
          [=](const GaitConfig& c) { return std::string(ref(c) ? "true" : "false"); }};
}

template <class Access>
Field stringField(std::string path, Access ref, std::vector<std::string> choices, std::string doc) {
  const std::string expected = choices.empty() ? "a string" : "one of " + joined(choices);
  return {path,
          choices.empty() ? "string" : "choice",
          expected,
          doc,
          [=](const toml::node& node, GaitConfig& c, const std::string& file) {
            if (!node.is_string()) wrongType(file, path, expected, node);
            const std::string v = node.value<std::string>().value();
            if (!choices.empty() && std::find(choices.begin(), choices.end(), v) == choices.end())
              throw UserError(file, path, "'" + v + "'", expected);
            ref(c) = v;
          },
          [=](const GaitConfig& c) { return quoted(ref(c)); }};
}

/// A typed choice: its names and docs come from the choice table of its type (gait/choices.hpp).
template <class E, class Access>
Field choiceField(std::string path, Access ref, std::string doc) {
  const std::string expected = "one of " + joined(gait::choiceNames<E>());
  for (size_t k = 0; k < gait::choicesOf<E>().size(); ++k) {
    const gait::Choice<E>& c = gait::choicesOf<E>()[k];
    doc += (k ? ", `" : " Choices: `") + c.name + "` (" + c.doc + ")";
  }
  doc += ".";
  return {path,
          "choice",
          expected,
          doc,
          [=](const toml::node& node, GaitConfig& c, const std::string& file) {
            if (!node.is_string()) wrongType(file, path, expected, node);
            const std::string v = node.value<std::string>().value();
            const std::optional<E> value = gait::choiceNamed<E>(v);
            if (!value) throw UserError(file, path, "'" + v + "'", expected);
            ref(c) = *value;
          },
          [=](const GaitConfig& c) { return quoted(gait::nameOf(ref(c))); }};
}

/// A table of names, each with a positive number (weakness factors, per-joint torque bounds); the names are
/// checked against the model when the problem is built.
template <class Access>
Field namedNumbersField(std::string path, Access ref, std::string expected, std::string doc) {
  return {path,
          "table",
          expected,
          doc,
          [=](const toml::node& node, GaitConfig& c, const std::string& file) {
            const toml::table* t = node.as_table();
            if (!t) wrongType(file, path, "a table of " + expected, node);
            for (const auto& [key, value] : *t) {
              const std::string at = path + "." + std::string(key.str());
              if (!value.is_number()) wrongType(file, at, "a number > 0", value);
              const double f = value.template value<double>().value();
              if (!(f > 0.0) || !std::isfinite(f)) throw UserError(file, at, number(f), "a number > 0");
              ref(c)[std::string(key.str())] = f;
            }
          },
          [=](const GaitConfig& c) {
            std::string out = "{";
            for (const auto& [k, v] : ref(c))
              out += (out.size() > 1 ? ", " : " ") + tomlKey(k) + " = " + number(v);
            return out + (out.size() > 1 ? " }" : "}");
          }};
}

/// One pass-through Ipopt option of [solver.ipopt]: a string, an integer of int's range or a finite number,
/// of an option no key of [solver] sets.
std::variant<std::string, int, double> ipoptOption(const std::string& file, const std::string& name,
                                                   const toml::node& value) {
  const std::string path = "solver.ipopt." + name;
  const std::string own_key = keyOfIpoptOption(name);
  if (!own_key.empty())
    throw UserError::problem(file, path, "this option is set by " + own_key + ": set it there");
  if (value.is_string()) return value.value<std::string>().value();
  if (value.is_integer()) {
    const int64_t v = value.value<int64_t>().value();
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
      throw UserError(file, path, std::to_string(v), "an integer in [-2147483648, 2147483647] (Ipopt's int)");
    return static_cast<int>(v);
  }
  if (value.is_floating_point()) {
    const double v = value.value<double>().value();
    if (!std::isfinite(v)) throw UserError(file, path, number(v), "a finite number");
    return v;
  }
  wrongType(file, path, "a string, integer or number", value);
}

Field ipoptField() {
  const std::string path = "solver.ipopt";
  return {path,
          "table",
          "option = string, integer or number",
          "Any Ipopt option, passed through unchanged (e.g. mu_strategy = \"adaptive\").",
          [=](const toml::node& node, GaitConfig& c, const std::string& file) {
            const toml::table* t = node.as_table();
            if (!t) wrongType(file, path, "a table of Ipopt options", node);
            for (const auto& [key, value] : *t) {
              const std::string name(key.str());
              c.solver.ipopt[name] = ipoptOption(file, name, value);
            }
          },
          [](const GaitConfig& c) {
            std::string out = "{";
            for (const auto& [k, v] : c.solver.ipopt) {
              out += (out.size() > 1 ? ", " : " ") + tomlKey(k) + " = ";
              if (const auto* s = std::get_if<std::string>(&v))
                out += quoted(*s);
              else if (const auto* i = std::get_if<int>(&v))
                out += std::to_string(*i);
              else
                out += number(std::get<double>(v));
            }
            return out + (out.size() > 1 ? " }" : "}");
          }};
}

std::vector<std::string> subjectChoices() {
  std::vector<std::string> names = biomech::referenceSubjectNames();
  names.push_back("custom");
  return names;
}

const std::vector<Field>& fields() {
  static const std::vector<Field> all = [] {
    const std::vector<std::string> linear_solvers = {"mumps", "ma27", "ma57",   "ma77",
                                                     "ma86",  "ma97", "pardiso"};
    return std::vector<Field>{
        stringField(
            "patient.file", [](auto& c) -> auto& { return c.patient.file; }, {},
            "A patient file (TOML, relative to this file) holding the patient: any of model.subject, height, "
            "mass, sex, gait.injured_side, [actuation.weakness], [actuation.joint_max_torque] and "
            "[weight_bearing], in the same sections and keys as here. This file's own keys take precedence, "
            "so one patient serves many studies. A result's config.toml has the patient's values written "
            "out (and the file as a comment)."),
        stringField(
            "model.subject", [](auto& c) -> auto& { return c.model.subject; }, subjectChoices(),
            "A reference subject, or custom (give height, mass, sex)."),
        numberField(
            "model.height", [](auto& c) -> auto& { return c.model.height; }, 0.0, 2.5, false,
            "Body height of a custom subject [m]."),
        numberField(
            "model.mass", [](auto& c) -> auto& { return c.model.mass; }, 0.0, 300.0, false,
            "Body mass of a custom subject [kg]."),
        choiceField<gait::Sex>(
            "model.sex", [](auto& c) -> auto& { return c.model.sex; },
            "Sex of a custom subject (selects de Leva's segment parameters)."),
        stringField(
            "model.file", [](auto& c) -> auto& { return c.model.file; }, {},
            "A full model file (TOML) to use instead of a subject; relative to this file. The file decides "
            "the "
            "model, so model.subject, height, mass, sex, dimension, crutch_length and crutch_mass must then "
            "be "
            "left out (giving one is an error, even at its default value), and a result's config.toml "
            "records "
            "none of them."),
        choiceField<gait::Dimension>(
            "model.dimension", [](auto& c) -> auto& { return c.model.dimension; }, "Model variant."),
        numberField(
            "model.crutch_length", [](auto& c) -> auto& { return c.model.crutch_length; }, 0.0, 1.5, false,
            "Crutch handgrip-to-tip length [m]; 0 = default from body height."),
        numberField(
            "model.crutch_mass", [](auto& c) -> auto& { return c.model.crutch_mass; }, 0.0, 5.0, true,
            "Mass of one crutch [kg]."),
        choiceField<gait::Pattern>(
            "gait.pattern", [](auto& c) -> auto& { return c.gait.pattern; }, "Crutch gait pattern."),
        choiceField<gait::Side>(
            "gait.injured_side", [](auto& c) -> auto& { return c.gait.injured_side; },
            "Side of the injured (non- or partially weight-bearing) leg."),
        numberField(
            "gait.stride", [](auto& c) -> auto& { return c.gait.stride; }, 0.1, 3.0, false,
            "Stride length: distance travelled over one cycle [m]."),
        numberField(
            "gait.speed", [](auto& c) -> auto& { return c.gait.speed; }, 0.05, 3.0, false,
            "Average forward speed [m/s]; cycle duration = stride / speed."),
        choiceField<gait::Periodicity>(
            "gait.periodicity", [](auto& c) -> auto& { return c.gait.periodicity; },
            "Periodicity of the cycle."),
        numberField(
            "gait.relaxed_tolerance_deg", [](auto& c) -> auto& { return c.gait.relaxed_tolerance_deg; }, 0.0,
            90.0, false, "Tolerance of relaxed periodicity [deg]."),
        choiceField<gait::Actuation>(
            "actuation.type", [](auto& c) -> auto& { return c.actuation.type; },
            "How the joints are driven."),
        stringField(
            "actuation.mtg_set", [](auto& c) -> auto& { return c.actuation.mtg_set; }, {},
            "MTG parameter set (a file in models/mtg, without .toml); default: by the subject's sex."),
        booleanField(
            "actuation.activation_dynamics", [](auto& c) -> auto& { return c.actuation.activation_dynamics; },
            "First-order activation dynamics for the MTGs."),
        booleanField(
            "actuation.passive_torques", [](auto& c) -> auto& { return c.actuation.passive_torques; },
            "Passive joint torques at every actuated joint, for every actuation type: PredSim's exponential "
            "range-limit torques (Falisse et al. 2019, after Anderson & Pandy 2001) and damping 0.1 N m "
            "s/rad "
            "(with MTGs also the generators' own passive curves where no limit row exists). false: none, so "
            "joint ranges act as free hard stops."),
        numberField(
            "actuation.residual_force_bound",
            [](auto& c) -> auto& { return c.actuation.residual_force_bound; }, 0.0, 1e4, false,
            "Bound of the pelvis residual forces [N]."),
        numberField(
            "actuation.residual_moment_bound",
            [](auto& c) -> auto& { return c.actuation.residual_moment_bound; }, 0.0, 1e4, false,
            "Bound of the pelvis residual moments [N m]."),
        numberField(
            "actuation.max_torque", [](auto& c) -> auto& { return c.actuation.max_torque; }, 0.0, 1e4, true,
            "Bound of ideal joint torques [N m]."),
        namedNumbersField(
            "actuation.joint_max_torque", [](auto& c) -> auto& { return c.actuation.joint_max_torque; },
            "coordinate name = torque bound [N m] > 0",
            "Ideal torques: a bound of its own for a coordinate's torque, in place of max_torque "
            "(knee_angle_r = 120); weakness then scales it per direction. Not with mtg (an MTG's capacity "
            "comes from its parameter set)."),
        namedNumbersField(
            "actuation.weakness", [](auto& c) -> auto& { return c.actuation.weakness; },
            "muscle group or generator name = scale factor > 0",
            "Patient weakness: scales the maximum active torque of a muscle group, named "
            "<joint>_<direction>_<side> (knee_extension_r = 0.5, hip_abduction_l, ankle_plantarflexion_r, "
            "shoulder_flexion_r, back_extension) or by its MTG generator (\"knee_angle_r:extension\" = 0.5, "
            "quoted); `crutchgait info` lists both for a model. With MTGs it scales the generator's tau_max; "
            "with ideal torques the torque bound of the direction that group drives (knee_extension_r = 0.5 "
            "halves the knee's extending bound)."),
        choiceField<gait::WeightBearingMode>(
            "weight_bearing.mode", [](auto& c) -> auto& { return c.weight_bearing.mode; },
            "Weight bearing of the injured foot and the crutches."),
        numberField(
            "weight_bearing.injured_foot_max",
            [](auto& c) -> auto& { return c.weight_bearing.injured_foot_max; }, 0.0, 3.0, false,
            "Upper bound of the injured foot's vertical force [body weights] (three-point)."),
        numberField(
            "weight_bearing.injured_foot_min",
            [](auto& c) -> auto& { return c.weight_bearing.injured_foot_min; }, 0.0, 3.0, false,
            "Lower bound of the injured foot's vertical force while the healthy foot swings [body weights]."),
        numberField(
            "weight_bearing.crutch_max", [](auto& c) -> auto& { return c.weight_bearing.crutch_max; }, 0.0,
            5.0, false, "Upper bound of each crutch's vertical force [body weights]."),
        numberField(
            "weight_bearing.tolerated_load", [](auto& c) -> auto& { return c.weight_bearing.tolerated_load; },
            0.0, 3.0, false,
            "With mode = free: the injured foot's vertical load the patient bears without protecting the "
            "limb [body weights] (e.g. a prescribed partial weight bearing); load above it is penalised by "
            "objective.protection."),
        choiceField<gait::GrfFormulation>(
            "contact.grf", [](auto& c) -> auto& { return c.contact.grf; },
            "Formulation of the ground reaction forces."),
        numberField(
            "contact.foot_stiffness", [](auto& c) -> auto& { return c.contact.foot_stiffness; }, 0.0, 1e10,
            true, "Hunt-Crossley plane-strain modulus of the foot spheres [N/m^2]."),
        numberField(
            "contact.foot_dissipation", [](auto& c) -> auto& { return c.contact.foot_dissipation; }, 0.0,
            100.0, false, "Hunt-Crossley dissipation of the foot spheres [s/m]."),
        numberField(
            "contact.foot_friction", [](auto& c) -> auto& { return c.contact.foot_friction; }, 0.0, 5.0,
            false, "Dynamic friction coefficient of the foot spheres."),
        numberField(
            "contact.foot_friction_transition",
            [](auto& c) -> auto& { return c.contact.foot_friction_transition; }, 0.0, 10.0, true,
            "Slip speed at which foot friction saturates [m/s]; smaller = less creep in stance, stiffer "
            "problem."),
        numberField(
            "contact.crutch_stiffness", [](auto& c) -> auto& { return c.contact.crutch_stiffness; }, 0.0, 1e9,
            true, "Crutch tip stiffness k in k d^1.5 + c d^1.5 dd [N/m^1.5]."),
        numberField(
            "contact.crutch_damping", [](auto& c) -> auto& { return c.contact.crutch_damping; }, 0.0, 1e9,
            false, "Crutch tip damping c [N s/m^2.5]."),
        integerField(
            "mesh.intervals", [](auto& c) -> auto& { return c.mesh.intervals; }, 4, 2000,
            "Number of mesh intervals over the cycle."),
        integerField(
            "mesh.degree", [](auto& c) -> auto& { return c.mesh.degree; }, 1, 10,
            "Collocation points per interval (Radau)."),
        booleanField(
            "mesh.refine", [](auto& c) -> auto& { return c.mesh.refine; },
            "After a converged solve, split the intervals whose mesh error exceeds mesh.tolerance and solve "
            "again, until every interval meets it (docs/gait.md, Mesh refinement)."),
        numberField(
            "mesh.tolerance", [](auto& c) -> auto& { return c.mesh.tolerance; }, 1e-12, 1.0, true,
            "Largest relative mesh error of an interval a refined mesh accepts."),
        integerField(
            "mesh.max_passes", [](auto& c) -> auto& { return c.mesh.max_passes; }, 0, 20,
            "Refined solves after the first, at most."),
        integerField(
            "mesh.max_intervals", [](auto& c) -> auto& { return c.mesh.max_intervals; }, 4, 2000,
            "Intervals a refined mesh may have at most (a pass beyond it is not made)."),
        numberField(
            "objective.effort", [](auto& c) -> auto& { return c.objective.effort; }, 0.0, 1e9, false,
            "Weight of torques^2 (ideal torques) or activations^2 (MTG)."),
        numberField(
            "objective.joint_power", [](auto& c) -> auto& { return c.objective.joint_power; }, 0.0, 1e9,
            false, "Weight of joint power^2."),
        numberField(
            "objective.jerk", [](auto& c) -> auto& { return c.objective.jerk; }, 0.0, 1e9, false,
            "Weight of jerk^2 (torque_jerk) or torque rate^2 (torque_tau)."),
        numberField(
            "objective.accelerations", [](auto& c) -> auto& { return c.objective.accelerations; }, 0.0, 1e9,
            false, "Weight of joint accelerations^2."),
        numberField(
            "objective.residuals", [](auto& c) -> auto& { return c.objective.residuals; }, 0.0, 1e9, false,
            "Weight of residual actuators^2."),
        numberField(
            "objective.grf_rate", [](auto& c) -> auto& { return c.objective.grf_rate; }, 0.0, 1e9, false,
            "Weight of the rate of vertical contact forces^2 (against impact spikes)."),
        numberField(
            "objective.foot_slip", [](auto& c) -> auto& { return c.objective.foot_slip; }, 0.0, 1e9, false,
            "Weight of the foot spheres' squared slip power, (compressive vertical force in body weights x "
            "slip speed / friction transition speed)^2 (against stance creep of the smooth friction law; an "
            "adhesive sphere weighs nothing, so the term is never negative). 10: a sphere carrying a tenth "
            "of body weight then weighs its slip as a load-weighted slip of weight 1 would."),
        numberField(
            "objective.protection", [](auto& c) -> auto& { return c.objective.protection; }, 0.0, 1e9, false,
            "With weight_bearing.mode = free: weight of the injured foot's vertical load above "
            "weight_bearing.tolerated_load, (excess in body weights)^2 (the protective unloading of a "
            "painful "
            "or healing limb, traded against the effort of the arms and the other leg). Not used in bounded "
            "mode."),
        choiceField<gait::GuessType>(
            "guess.type", [](auto& c) -> auto& { return c.guess.type; }, "Initial guess of the solve."),
        stringField(
            "guess.file", [](auto& c) -> auto& { return c.guess.file; }, {},
            "Result folder or result.json (solution), or motion file (motion); relative to this file. A "
            "solution guess carries the folder's final NLP iterate (nlp_iterate.csv: every variable and "
            "multiplier): on the same mesh every value and multiplier carries over and Ipopt starts "
            "there, its warm-start options keeping it close; on another mesh (or from a folder without "
            "the file) the states and controls of states.sto and controls.sto, interpolated and "
            "stretched onto this cycle's duration and stride, with Ipopt's default start."),
        numberField(
            "solver.tolerance", [](auto& c) -> auto& { return c.solver.tolerance; }, 0.0, 1.0, true,
            "Ipopt convergence tolerance."),
        integerField(
            "solver.max_iterations", [](auto& c) -> auto& { return c.solver.max_iterations; }, 0, 1000000,
            "Ipopt iteration limit of the whole run, every continuation stage included."),
        choiceField<gait::ContinuationMode>(
            "solver.continuation", [](auto& c) -> auto& { return c.solver.continuation; },
            "What the run does when the direct solve is no success (not converged, or unphysical)."),
        integerField(
            "solver.direct_iterations", [](auto& c) -> auto& { return c.solver.direct_iterations; }, 1,
            1000000,
            "With continuation = auto: the iterations the direct solve may take before the run turns to "
            "continuation (a direct solve that has not converged by then is taken as stalled; so is one "
            "whose "
            "constraint violation stayed above 10 for its first 100 iterations). A "
            "configuration at the reference speed, stride and weight-bearing limits has no easier neighbour: "
            "its direct solve may take every iteration."),
        stringField(
            "solver.linear_solver", [](auto& c) -> auto& { return c.solver.linear_solver; }, linear_solvers,
            "Ipopt linear solver; one that is not available is an error."),
        stringField(
            "solver.hessian", [](auto& c) -> auto& { return c.solver.hessian; }, {"exact", "limited-memory"},
            "Exact Hessian of the Lagrangian, or L-BFGS."),
        integerField(
            "solver.print_level", [](auto& c) -> auto& { return c.solver.print_level; }, 0, 12,
            "Ipopt's own output (0: only crutchgait's progress lines)."),
        stringField(
            "solver.stop_file", [](auto& c) -> auto& { return c.solver.stop_file; }, {},
            "A file whose appearance stops the run cleanly at the solver's next iteration, as Ctrl-C does: "
            "the result folder is written with status 'interrupted' (exit code 3). Relative to the working "
            "directory; it must not exist when the run starts; '' = none. The command-line option "
            "--stop-file overrides it."),
        numberField(
            "solver.max_wall_time", [](auto& c) -> auto& { return c.solver.max_wall_time; }, 0.0, 1e9, false,
            "Seconds of wall-clock time the run's solves may take, every continuation stage included and "
            "counted from the start of the run's first solve (building and taping included); 0 = no limit. "
            "When it passes, the solve stops at its next iteration with status 'wall-time limit reached' "
            "and the result folder is written from that iterate (exit code 3). Ipopt's max_cpu_time, which "
            "counts CPU time, can be given in [solver.ipopt]."),
        ipoptField(),
        stringField(
            "output.folder", [](auto& c) -> auto& { return c.output.folder; }, {},
            "Result folder; relative to the working directory."),
        booleanField(
            "output.plots", [](auto& c) -> auto& { return c.output.plots; },
            "Write the plots after the solve."),
        booleanField(
            "output.animation", [](auto& c) -> auto& { return c.output.animation; },
            "Write the stick-figure animation after the solve."),
        booleanField(
            "output.overwrite", [](auto& c) -> auto& { return c.output.overwrite; },
            "Replace an existing result folder (otherwise a numbered sibling is made)."),
    };
  }();
  return all;
}

const Field* findField(const std::string& path) {
  for (const Field& f : fields())
    if (f.path == path) return &f;
  return nullptr;
}

/// Keys valid directly under `prefix` ("" for the top level): section names or field names.
std::vector<std::string> keysUnder(const std::string& prefix) {
  std::set<std::string> keys;
  for (const Field& f : fields()) {
    if (f.path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = f.path.substr(prefix.size());
    keys.insert(rest.substr(0, rest.find('.')));
  }
  return {keys.begin(), keys.end()};
}

[[noreturn]] void unknownKey(const std::string& file, const std::string& prefix, const std::string& key) {
  const std::vector<std::string> valid = keysUnder(prefix);
  std::string message = "unknown key";
  if (const auto best = closestName(key, valid)) message += " (did you mean '" + prefix + *best + "'?)";
  message += "; valid keys here: " + joined(valid);
  throw UserError::problem(file, prefix + key, message);
}

void readTable(const toml::table& table, const std::string& prefix, GaitConfig& config,
               const std::string& file) {
  for (const auto& [key_node, value] : table) {
    const std::string key(key_node.str());
    const std::string path = prefix + key;
    if (const Field* f = findField(path)) {
      f->read(value, config, file);
    } else if (!keysUnder(path + ".").empty()) {
      const toml::table* sub = value.as_table();
      if (!sub) wrongType(file, path, "a table [" + path + "]", value);
      readTable(*sub, path + ".", config, file);
    } else {
      unknownKey(file, prefix, key);
    }
  }
}

void check(bool ok, const std::string& file, const std::string& key, const std::string& problem) {
  if (!ok) throw UserError::problem(file, key, problem);
}

/// The model keys a model file decides (its bodies, joints, masses, crutches and so its dimension): beside
/// model.file they would be ignored, and recorded although they are not what was solved.
const std::vector<std::string>& keysTheModelFileDecides() {
  static const std::vector<std::string> keys = {"model.subject",    "model.height",    "model.mass",
                                                "model.sex",        "model.dimension", "model.crutch_length",
                                                "model.crutch_mass"};
  return keys;
}

bool decidedByTheModelFile(const GaitConfig& c, const std::string& key) {
  return !c.model.file.empty() &&
         std::find(keysTheModelFileDecides().begin(), keysTheModelFileDecides().end(), key) !=
             keysTheModelFileDecides().end();
}

void rejectWhatTheModelFileDecides(const std::string& file, const std::string& key) {
  throw UserError::problem(file, key,
                           "is set, but model.file is set: the model file decides the model (its bodies, "
                           "joints, masses, crutches and so its dimension); leave " +
                               key + " out");
}

/// The least vertical load [body weights] the contacts in stance can carry within their weight-bearing limits
/// while the healthy foot swings (sampled over its swing).
double supportCapacity(const GaitConfig& c) {
  const gait::ContactSchedule schedule = gait::patternOf(c.gait.pattern).schedule(c.gait.injured_side);
  const gait::Limb healthy = gait::footOf(gait::opposite(c.gait.injured_side));
  const gait::Limb injured = gait::footOf(c.gait.injured_side);
  double least = kInf;
  for (int k = 1; k < 200; ++k) {
    const double s = k / 200.0;
    if (!schedule.inSwing(healthy, s)) continue;
    double capacity = 0.0;
    if (schedule.bearsWeight(injured) && !schedule.inSwing(injured, s))
      capacity += c.weight_bearing.injured_foot_max;
    for (gait::Limb crutch : {gait::Limb::RightCrutch, gait::Limb::LeftCrutch})
      if (!schedule.inSwing(crutch, s)) capacity += c.weight_bearing.crutch_max;
    least = std::min(least, capacity);
  }
  return least;
}

}  // namespace

void validateConfig(const GaitConfig& c, const std::string& file) {
  // Re-run every per-key check (a config built in code has not been through the reader).
  for (const Field& f : fields()) {
    GaitConfig copy = c;
    const toml::table parsed = toml::parse("v = " + f.write(c), file);
    f.read(*parsed.get("v"), copy, file);
  }
  const gait::ModelConfig& m = c.model;
  const GaitConfig defaults;
  for (const Field& f : fields())
    if (decidedByTheModelFile(c, f.path) && f.write(c) != f.write(defaults))
      rejectWhatTheModelFileDecides(file, f.path);
  if (m.subject == "custom" && m.file.empty()) {
    check(m.height >= 0.5, file, "model.height",
          "a custom subject needs a height in [0.5, 2.5] m, got " + number(m.height));
    check(m.mass >= 10.0, file, "model.mass",
          "a custom subject needs a mass in [10, 300] kg, got " + number(m.mass));
  } else {
    check(m.height == 0.0, file, "model.height",
          "is set, but model.subject is '" + m.subject + "'" +
              (m.file.empty() ? "" : " and model.file is set") +
              ": set model.subject = \"custom\" to give your own height and mass");
    check(m.mass == 0.0, file, "model.mass",
          "is set, but model.subject is '" + m.subject +
              "': set model.subject = \"custom\" to give your own mass");
  }
  const double height = gait::subjectHeight(m);
  if (height > 0.0) {
    // With legs of length L (hip height ~0.53 H) and the pelvis no lower than 0.8 L, the feet reach at most
    // 0.6 L ahead of and behind the hip: a stride beyond 2.4 L cannot be walked.
    const double max_stride = 2.4 * 0.53 * height;
    check(c.gait.stride <= max_stride, file, "gait.stride",
          "value " + number(c.gait.stride) + " m cannot be reached by the legs of a " + number(height) +
              " m subject (at most " + number(std::round(max_stride * 100) / 100) + " m)");
  }
  const gait::WeightBearingConfig& w = c.weight_bearing;
  if (w.mode == gait::WeightBearingMode::Bounded) {
    check(w.injured_foot_min <= w.injured_foot_max, file, "weight_bearing.injured_foot_min",
          "value " + number(w.injured_foot_min) +
              " is above weight_bearing.injured_foot_max = " + number(w.injured_foot_max));
    const double capacity = supportCapacity(c);
    check(capacity >= 1.0, file, "weight_bearing",
          "the contacts in stance can carry only " + number(capacity) +
              " body weights while the healthy foot "
              "swings in " +
              gait::nameOf(c.gait.pattern) + " gait (injured_foot_max = " + number(w.injured_foot_max) +
              ", crutch_max = " + number(w.crutch_max) + "; need >= 1)");
  }
  if (c.guess.type == gait::GuessType::Parametric)
    check(c.guess.file.empty(), file, "guess.file",
          "is set, but guess.type is 'parametric' (which uses no file)");
  else
    check(!c.guess.file.empty(), file, "guess.file",
          "guess.type '" + gait::nameOf(c.guess.type) + "' needs a file");
  check(!c.output.folder.empty(), file, "output.folder", "must not be empty");
  if (c.actuation.type == gait::Actuation::Mtg)
    check(c.actuation.joint_max_torque.empty(), file, "actuation.joint_max_torque",
          "is set, but actuation.type is 'mtg': an MTG's capacity comes from its parameter set (scale it "
          "with actuation.weakness)");
}

namespace {

toml::table parsedToml(const std::string& text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& at = e.source().begin;
    throw UserError::problem(source, "",
                             "TOML syntax error at line " + std::to_string(at.line) + ", column " +
                                 std::to_string(at.column) + ": " + std::string(e.description()));
  }
}

/// The keys a patient file may hold (a key, or a table whose every key it may hold).
bool isPatientKey(const std::string& path) {
  static const std::vector<std::string> keys = {"model.subject",
                                                "model.height",
                                                "model.mass",
                                                "model.sex",
                                                "gait.injured_side",
                                                "actuation.weakness",
                                                "actuation.joint_max_torque",
                                                "weight_bearing"};
  return std::any_of(keys.begin(), keys.end(),
                     [&](const std::string& k) { return path == k || path.rfind(k + ".", 0) == 0; });
}

void checkPatientKeys(const toml::table& table, const std::string& prefix, const std::string& file) {
  for (const auto& [key, value] : table) {
    const std::string path = prefix + std::string(key.str());
    if (isPatientKey(path)) continue;
    if (value.is_table() && !findField(path)) {
      checkPatientKeys(*value.as_table(), path + ".", file);
      continue;
    }
    throw UserError::problem(file, path,
                             "is no patient key; a patient file holds model.subject, height, mass, sex, "
                             "gait.injured_side, [actuation.weakness], [actuation.joint_max_torque] and "
                             "[weight_bearing] (set the rest in the configuration)");
  }
}

/// The directory relative files of configuration `source` are resolved against: its own, when it names a
/// file, else the working directory (TOML text from Python or a test).
std::filesystem::path baseDirOf(const std::string& source) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(source, ec)) return std::filesystem::path(source).parent_path();
  return std::filesystem::current_path();
}

/// `table` with the patient file it names merged under it (its own keys win), the file's path made absolute.
/// The patient's keys are checked against the patient file, so a mistake there is said of that file.
void applyPatientFile(toml::table& table, const std::string& source) {
  const toml::node* node = table.at_path("patient.file").node();
  if (!node || !node->is_string() || node->value<std::string>()->empty()) return;
  const std::filesystem::path given(*node->value<std::string>());
  const std::filesystem::path path =
      std::filesystem::absolute(given.is_absolute() ? given : baseDirOf(source) / given).lexically_normal();
  const std::string file = path.string();
  std::string text;
  try {
    text = readUserFile(file, "patient file", kSmallFileLimit);
  } catch (const UserError& e) {
    throw UserError::problem(source, "patient.file", e.what());
  }
  toml::table patient = parsedToml(text, file);
  checkPatientKeys(patient, "", file);
  GaitConfig checked;
  readTable(patient, "", checked, file);
  mergeTomlInto(patient, table);
  table = std::move(patient);
  table.at_path("patient.file").ref<std::string>() = file;
}

}  // namespace

gait::GaitConfig parseConfigToml(const std::string& text, const std::string& source) {
  toml::table table = parsedToml(text, source);
  applyPatientFile(table, source);
  GaitConfig config;
  readTable(table, "", config, source);
  for (const std::string& key : keysTheModelFileDecides())  // also those given their default value
    if (decidedByTheModelFile(config, key) && table.at_path(key)) rejectWhatTheModelFileDecides(source, key);
  validateConfig(config, source);
  return config;
}

std::string keyOfIpoptOption(const std::string& name) {
  static const std::map<std::string, std::string> keys = {{"tol", "solver.tolerance"},
                                                          {"max_iter", "solver.max_iterations"},
                                                          {"linear_solver", "solver.linear_solver"},
                                                          {"hessian_approximation", "solver.hessian"},
                                                          {"print_level", "solver.print_level"},
                                                          // no Ipopt option: crutchgait's own
                                                          {"max_wall_time", "solver.max_wall_time"}};
  const auto it = keys.find(name);
  return it == keys.end() ? "" : it->second;
}

gait::GaitConfig readConfigFile(const std::string& path) {
  return parseConfigToml(readUserFile(path, "configuration file", kSmallFileLimit), path);
}

std::string configToToml(const GaitConfig& config) {
  std::string out = "# crutchgait configuration (every key; see docs/config.md)\n";
  std::string section;
  for (const Field& f : fields()) {
    if (decidedByTheModelFile(config, f.path)) continue;  // the model file says what they are
    const size_t dot = f.path.rfind('.');
    const std::string table = f.path.substr(0, dot);
    if (table != section) {
      out += "\n[" + table + "]\n";
      section = table;
    }
    const std::string line = f.path.substr(dot + 1) + " = " + f.write(config) + "\n";
    // The patient's values are written out in their sections: the file is only recorded.
    out += f.path == "patient.file" && !config.patient.file.empty()
               ? "# " + line.substr(0, line.size() - 1) + "  (its values are written out below)\n"
               : line;
  }
  return out;
}

std::vector<ConfigKeyInfo> configSchema() {
  std::vector<ConfigKeyInfo> out;
  const GaitConfig defaults;
  for (const Field& f : fields()) out.push_back({f.path, f.type, f.write(defaults), f.expected, f.doc});
  return out;
}

}  // namespace crutchgait::run
