#include "crutchgait/run/result_folder.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "crutchgait/gait/joint_loads.hpp"
#include "crutchgait/gait/physics_checks.hpp"
#include "crutchgait/gait/problem.hpp"
#include "crutchgait/gait/weight_bearing.hpp"
#include "crutchgait/io/model_file.hpp"
#include "crutchgait/io/nlp_iterate_file.hpp"
#include "crutchgait/io/osim_export.hpp"
#include "crutchgait/io/xml_text.hpp"
#include "crutchgait/run/config_file.hpp"

namespace crutchgait::run {

namespace fs = std::filesystem;
using gait::GaitResult;
using gait::TimeSeries;
using Json = nlohmann::ordered_json;

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

/// One table of the folder: written as `<stem>.sto|.mot` (OpenSim) and `<stem>.csv`.
struct Table {
  std::string stem;
  std::string extension;  ///< ".sto" or ".mot"
  bool in_degrees = false;
  std::vector<std::string> columns;  ///< including "time"
  std::vector<std::string> units;    ///< per column: "s", "deg", "rad", "m", "N", "N m", ... ("" = none)
  Eigen::MatrixXd values;            ///< rows x columns
  std::vector<std::pair<std::string, std::string>> header;  ///< extra key=value lines of the .sto header
};

/// Rows to write: a row whose time equals the previous row's (a phase junction) is written once, so the
/// files keep the strictly increasing time OpenSim's tables require.
std::vector<Eigen::Index> distinctTimeRows(const Eigen::VectorXd& time) {
  std::vector<Eigen::Index> rows;
  for (Eigen::Index k = 0; k < time.size(); ++k)
    if (rows.empty() || time(k) != time(rows.back())) rows.push_back(k);
  return rows;
}

class TableBuilder {
 public:
  TableBuilder(std::string stem, std::string extension, const Eigen::VectorXd& time, bool in_degrees = false)
      : rows_(distinctTimeRows(time)) {
    table_.stem = std::move(stem);
    table_.extension = std::move(extension);
    table_.in_degrees = in_degrees;
    add("time", "s", time, 1.0);
  }
  /// A column of `source` rows (before de-duplication), times `scale`.
  void add(const std::string& name, const std::string& unit, const Eigen::VectorXd& source, double scale) {
    Eigen::VectorXd column(static_cast<Eigen::Index>(rows_.size()));
    for (size_t r = 0; r < rows_.size(); ++r) column(static_cast<Eigen::Index>(r)) = scale * source(rows_[r]);
    table_.columns.push_back(name);
    table_.units.push_back(unit);
    columns_.push_back(std::move(column));
  }
  void addHeader(const std::string& key, const std::string& value) { table_.header.emplace_back(key, value); }
  Table build() {
    table_.values.resize(static_cast<Eigen::Index>(rows_.size()), static_cast<Eigen::Index>(columns_.size()));
    for (size_t c = 0; c < columns_.size(); ++c)
      table_.values.col(static_cast<Eigen::Index>(c)) = columns_[c];
    return std::move(table_);
  }

 private:
  std::vector<Eigen::Index> rows_;
  std::vector<Eigen::VectorXd> columns_;
  Table table_;
};

void requireRows(const Eigen::MatrixXd& values, Eigen::Index rows, const std::string& what) {
  if (values.rows() != rows)
    throw std::invalid_argument("writeResultFolder: " + what + " has " + std::to_string(values.rows()) +
                                " rows, expected " + std::to_string(rows) +
                                " (one per entry of result.time)");
}

void requireColumns(const TimeSeries& series, const std::string& what) {
  if (series.values.cols() != static_cast<Eigen::Index>(series.names.size()))
    throw std::invalid_argument("writeResultFolder: " + what + " has " +
                                std::to_string(series.values.cols()) + " columns but " +
                                std::to_string(series.names.size()) + " names");
}

/// Units of a quantity named after a coordinate; `order` 0 = position, 1 = rate, 2 = acceleration;
/// `generalized_force` for torques/forces.
std::string coordinateUnit(const multibody::Model& model, const std::string& name, int order,
                           bool generalized_force = false) {
  if (!model.hasCoordinate(name)) return "";
  const bool rotation =
      model.coordinates()[model.coordinateIndex(name)].type == multibody::MotionType::Rotation;
  if (generalized_force) return rotation ? "N m" : "N";
  static const char* rotation_units[] = {"rad", "rad/s", "rad/s^2"};
  static const char* translation_units[] = {"m", "m/s", "m/s^2"};
  return rotation ? rotation_units[order] : translation_units[order];
}

/// Units of an OCP state or control by its name: a coordinate (position), or a coordinate with a rate
/// suffix; "" when the name says nothing (SI in any case).
std::string ocpVariableUnit(const multibody::Model& model, const std::string& name) {
  static const std::vector<std::pair<std::string, int>> suffixes = {
      {"_speed", 1}, {"_u", 1}, {"_qd", 1}, {"_acceleration", 2}, {"_acc", 2}, {"_qdd", 2}};
  if (model.hasCoordinate(name)) return coordinateUnit(model, name, 0);
  for (const auto& [suffix, order] : suffixes)
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      return coordinateUnit(model, name.substr(0, name.size() - suffix.size()), order);
  if (name.rfind("tau_", 0) == 0) return coordinateUnit(model, name.substr(4), 0, true);
  return "";
}

Table coordinatesTable(const GaitResult& r, const multibody::Model& model) {
  requireColumns(r.coordinates, "coordinates");
  requireRows(r.coordinates.values, r.time.size(), "coordinates");
  TableBuilder t("coordinates", ".mot", r.time, true);
  for (size_t c = 0; c < r.coordinates.names.size(); ++c) {
    const std::string& name = r.coordinates.names[c];
    const std::string unit = coordinateUnit(model, name, 0);
    const bool rotation = unit == "rad";
    t.add(name, rotation ? "deg" : unit, r.coordinates.values.col(static_cast<Eigen::Index>(c)),
          rotation ? kRadToDeg : 1.0);
  }
  return t.build();
}

Table seriesTable(const std::string& stem, const GaitResult& r, const TimeSeries& series,
                  const std::function<std::string(const std::string&)>& unit,
                  const std::string& suffix = "") {
  requireColumns(series, stem);
  requireRows(series.values, r.time.size(), stem);
  TableBuilder t(stem, ".sto", r.time);
  for (size_t c = 0; c < series.names.size(); ++c)
    t.add(series.names[c] + suffix, unit(series.names[c]), series.values.col(static_cast<Eigen::Index>(c)),
          1.0);
  return t.build();
}

/// Torques: inverse dynamics (`<coordinate>_id`), actuators (`<coordinate>_actuator`) and pelvis
/// residuals (`<name>_residual`) side by side.
Table torquesTable(const GaitResult& r, const multibody::Model& model) {
  TableBuilder t("torques", ".sto", r.time);
  const auto addAll = [&](const TimeSeries& series, const std::string& what, const std::string& suffix) {
    requireColumns(series, what);
    if (series.empty()) return;
    requireRows(series.values, r.time.size(), what);
    for (size_t c = 0; c < series.names.size(); ++c) {
      std::string base = series.names[c];
      if (base.rfind("residual_", 0) == 0) base = base.substr(9);
      std::string unit = coordinateUnit(model, base, 0, true);
      t.add(series.names[c] + suffix, unit, series.values.col(static_cast<Eigen::Index>(c)), 1.0);
    }
  };
  addAll(r.joint_torques_id, "joint_torques_id", "_id");
  addAll(r.joint_torques_actuator, "joint_torques_actuator", "_actuator");
  addAll(r.joint_torques_passive, "joint_torques_passive", "_passive");
  addAll(r.residuals, "residuals", "_residual");
  return t.build();
}

/// Units of a joint_loads.sto column by its component suffix (_fx.._fz, _mx.._mz, _px.._pz).
std::string jointLoadUnit(const std::string& name) {
  const char kind = name.size() >= 2 ? name[name.size() - 2] : ' ';
  return kind == 'f' ? "N" : kind == 'm' ? "N m" : "m";
}

/// The OCP's own variables (states at the state nodes, or controls at the collocation points) of all
/// phases in one table: the union of the phases' names, NaN where a phase lacks a variable.
Table ocpTable(const GaitResult& r, const multibody::Model& model, bool states) {
  std::vector<std::string> names;
  Eigen::Index rows = 0;
  for (const nlp::PhaseSolution& p : r.ocp.phases) {
    for (const std::string& n : states ? p.state_names : p.control_names)
      if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
    rows += states ? p.time.size() : p.control_time.size();
  }
  Eigen::VectorXd time(rows);
  Eigen::MatrixXd values = Eigen::MatrixXd::Constant(rows, static_cast<Eigen::Index>(names.size()), NAN);
  Eigen::Index row = 0;
  for (const nlp::PhaseSolution& p : r.ocp.phases) {
    const Eigen::VectorXd& t = states ? p.time : p.control_time;
    const Eigen::MatrixXd& v = states ? p.states : p.controls;
    const std::vector<std::string>& own = states ? p.state_names : p.control_names;
    if (v.rows() != t.size() || v.cols() != static_cast<Eigen::Index>(own.size()))
      throw std::invalid_argument("writeResultFolder: phase '" + p.name + "' " +
                                  (states ? "states" : "controls") + " are " + std::to_string(v.rows()) +
                                  " x " + std::to_string(v.cols()) + ", expected " +
                                  std::to_string(t.size()) + " x " + std::to_string(own.size()));
    for (Eigen::Index k = 0; k < t.size(); ++k, ++row) {
      time(row) = t(k);
      for (size_t c = 0; c < own.size(); ++c) {
        const auto col = std::find(names.begin(), names.end(), own[c]) - names.begin();
        values(row, col) = v(k, static_cast<Eigen::Index>(c));
      }
    }
  }
  TableBuilder b(states ? "states" : "controls", ".sto", time);
  for (size_t c = 0; c < names.size(); ++c)
    b.add(names[c], ocpVariableUnit(model, names[c]), values.col(static_cast<Eigen::Index>(c)), 1.0);
  return b.build();
}

/// The states (coordinate values and speeds) and controls (actuator torque / optimal force) of the result
/// as a MocoTrajectory file: columns named by OpenSim paths, states first, with the num_* header keys
/// MocoTrajectory(path) reads.
Table trajectoryTable(const GaitResult& r, const multibody::Model& model,
                      const std::vector<io::OsimActuator>& actuators) {
  requireColumns(r.speeds, "speeds");
  requireRows(r.speeds.values, r.time.size(), "speeds");
  TableBuilder t("trajectory", ".sto", r.time);
  const auto& names = r.coordinates.names;
  for (const char* variable : {"value", "speed"}) {
    const TimeSeries& series = variable[0] == 'v' ? r.coordinates : r.speeds;
    for (size_t c = 0; c < names.size(); ++c)
      t.add(io::osimStatePath(model, names[c], variable), coordinateUnit(model, names[c], variable[0] == 's'),
            series.values.col(static_cast<Eigen::Index>(c)), 1.0);
  }
  const std::vector<std::string>& torques = r.joint_torques_actuator.names;
  for (const io::OsimActuator& a : actuators) {
    const auto column = std::find(torques.begin(), torques.end(), a.coordinate) - torques.begin();
    if (column == static_cast<std::ptrdiff_t>(torques.size()))
      throw std::invalid_argument("writeResultFolder: joint_torques_actuator has no column '" + a.coordinate +
                                  "' for its OpenSim actuator");
    t.add("/forceset/" + io::osimActuatorName(a.coordinate), "",
          r.joint_torques_actuator.values.col(static_cast<Eigen::Index>(column)), 1.0 / a.optimal_force);
  }
  const std::string zero = "0";
  t.addHeader("num_states", std::to_string(2 * names.size()));
  t.addHeader("num_controls", std::to_string(actuators.size()));
  for (const char* key : {"num_multipliers", "num_derivatives", "num_slacks", "num_parameters"})
    t.addHeader(key, zero);
  return t.build();
}

/// Force, point and torque columns `<prefix>_force_v{x,y,z}`, `<prefix>_force_p{x,y,z}`,
/// `<prefix>_torque_{x,y,z}` in OpenSim's external-loads layout, world frame.
void addWrenchColumns(TableBuilder& t, const std::string& prefix, const Eigen::MatrixXd& force,
                      const Eigen::MatrixXd& point, const Eigen::MatrixXd& torque, Eigen::Index samples) {
  static const char axes[] = {'x', 'y', 'z'};
  for (const auto* m : {&force, &point, &torque}) {
    requireRows(*m, samples, "load '" + prefix + "'");
    if (m->cols() != 3)
      throw std::invalid_argument("writeResultFolder: load '" + prefix + "' has " +
                                  std::to_string(m->cols()) + " columns, expected 3 (x, y, z)");
  }
  for (int a = 0; a < 3; ++a) t.add(prefix + "_force_v" + axes[a], "N", force.col(a), 1.0);
  for (int a = 0; a < 3; ++a) t.add(prefix + "_force_p" + axes[a], "m", point.col(a), 1.0);
  for (int a = 0; a < 3; ++a) t.add(prefix + "_torque_" + axes[a], "N m", torque.col(a), 1.0);
}

/// GRF per foot and crutch (each reduced to its centre of pressure): what a biomechanist plots.
Table grfTable(const GaitResult& r) {
  TableBuilder t("grf", ".mot", r.time);
  for (const gait::ContactTrajectory& c : r.contacts)
    addWrenchColumns(t, c.name, c.force, c.point, c.torque, r.time.size());
  return t.build();
}

/// The same loads body by body (a foot's calcn and toes separately), columns named after the body: what
/// external_loads.xml applies, so that OpenSim's inverse dynamics sees the forces where the engine does.
Table bodyLoadsTable(const GaitResult& r) {
  TableBuilder t("external_loads", ".mot", r.time);
  for (const gait::ContactTrajectory& c : r.contacts)
    for (const gait::BodyLoad& b : c.body_loads)
      addWrenchColumns(t, b.body, b.force, b.point, b.torque, r.time.size());
  return t.build();
}

std::string headerValue(double v) {
  return io::detail::number(v);
}

/// OpenSim storage text (version 1): name line, key=value lines (OpenSim keeps unknown keys as metadata),
/// endheader, the column names, tab-separated rows.
std::string storageText(const Table& t, const GaitResult& r) {
  std::ostringstream out;
  out << t.stem << "\nversion=1\nnRows=" << t.values.rows() << "\nnColumns=" << t.values.cols()
      << "\ninDegrees=" << (t.in_degrees ? "yes" : "no") << "\nsuccess=" << (r.success() ? "true" : "false")
      << "\nstatus=" << r.status() << "\nobjective=" << headerValue(r.ocp.objective)
      << "\niterations=" << r.ocp.iterations << "\nunits=SI" << (t.in_degrees ? ", rotations in degrees" : "")
      << "\n";
  for (const auto& [key, value] : t.header) out << key << "=" << value << "\n";
  out << "endheader\n";
  for (size_t c = 0; c < t.columns.size(); ++c) out << (c ? "\t" : "") << t.columns[c];
  out << "\n";
  for (Eigen::Index i = 0; i < t.values.rows(); ++i) {
    for (Eigen::Index j = 0; j < t.values.cols(); ++j)
      out << (j ? "\t" : "") << io::detail::number(t.values(i, j));
    out << "\n";
  }
  return out.str();
}

/// "N m" -> "Nm", "rad/s^2" -> "rad_per_s2": a unit as a suffix of a CSV column name.
std::string unitSuffix(const std::string& unit) {
  std::string out;
  for (size_t i = 0; i < unit.size(); ++i) {
    const char ch = unit[i];
    if (ch == ' ' || ch == '^') continue;
    if (ch == '/')
      out += "_per_";
    else
      out += ch;
  }
  return out;
}

std::string csvText(const Table& t) {
  std::ostringstream out;
  for (size_t c = 0; c < t.columns.size(); ++c)
    out << (c ? "," : "")
        << io::detail::csvField(t.columns[c] + (t.units[c].empty() ? "" : "_" + unitSuffix(t.units[c])));
  out << "\n";
  for (Eigen::Index i = 0; i < t.values.rows(); ++i) {
    for (Eigen::Index j = 0; j < t.values.cols(); ++j)
      out << (j ? "," : "") << io::detail::number(t.values(i, j));
    out << "\n";
  }
  return out.str();
}

std::string externalLoadsXml(const GaitResult& r) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<OpenSimDocument Version=\"40000\">\n"
      << "  <ExternalLoads name=\"crutchgait_grf\">\n    <objects>\n";
  for (const gait::ContactTrajectory& c : r.contacts)
    for (const gait::BodyLoad& b : c.body_loads) {
      const std::string name = io::detail::xmlEscape(b.body);
      out << "      <ExternalForce name=\"" << name << "\">\n"
          << "        <applied_to_body>" << name << "</applied_to_body>\n"
          << "        <force_expressed_in_body>ground</force_expressed_in_body>\n"
          << "        <point_expressed_in_body>ground</point_expressed_in_body>\n"
          << "        <force_identifier>" << name << "_force_v</force_identifier>\n"
          << "        <point_identifier>" << name << "_force_p</point_identifier>\n"
          << "        <torque_identifier>" << name << "_torque_</torque_identifier>\n"
          << "        <data_source_name>external_loads.mot</data_source_name>\n"
          << "      </ExternalForce>\n";
    }
  out << "    </objects>\n    <groups />\n    <datafile>external_loads.mot</datafile>\n  </ExternalLoads>\n"
      << "</OpenSimDocument>\n";
  return out.str();
}

Json configJson(const gait::GaitConfig& config) {
  std::ostringstream text;
  text << toml::json_formatter{toml::parse(configToToml(config))};
  Json out = Json::parse(text.str());
  out["patient"]["file"] =
      config.patient.file;  // config.toml has it as a comment: its values are written out
  return out;
}

double ratio(double value, double reference) {
  return reference > 0.0 ? value / reference : NAN;
}

/// A number as JSON; NaN and infinities (which JSON lacks) become null.
Json number(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

Json historyJson(const std::vector<nlp::IterationRecord>& history) {
  Json out = Json::array();
  for (const nlp::IterationRecord& h : history)
    out.push_back({{"iteration", h.iteration},
                   {"objective", number(h.objective)},
                   {"inf_pr", number(h.primal_infeasibility)},
                   {"inf_du", number(h.dual_infeasibility)},
                   {"mu", number(h.barrier_parameter)},
                   {"step_norm", number(h.step_norm)},
                   {"regularization", number(h.regularization)},
                   {"alpha_du", number(h.dual_step)},
                   {"alpha_pr", number(h.primal_step)},
                   {"line_search_trials", h.line_search_trials},
                   {"restoration", h.restoration}});
  return out;
}

Json solverJson(const GaitResult& r) {
  const nlp::NlpSolution& s = r.ocp.nlp;
  Json ipopt = Json::object();
  for (const auto& [name, value] : r.config.solver.ipopt)
    std::visit([&ipopt, &name = name](const auto& v) { ipopt[name] = v; }, value);
  const nlp::Timing& t = s.timing;
  return {{"linear_solver", s.linear_solver.empty() ? r.config.solver.linear_solver : s.linear_solver},
          {"hessian_approximation",
           s.hessian_approximation.empty() ? r.config.solver.hessian : s.hessian_approximation},
          {"tolerance", r.config.solver.tolerance},
          {"max_iterations", r.config.solver.max_iterations},
          {"ipopt_options", ipopt},
          {"stop_reason", s.stop_reason},
          {"error", s.error},
          {"variables", r.ocp.variables},
          {"constraints", r.ocp.constraints},
          {"jacobian_nonzeros", r.ocp.jacobian_nonzeros},
          {"hessian_nonzeros", r.ocp.hessian_nonzeros},
          {"evaluations",
           {{"objective", t.objective_evaluations},
            {"gradient", t.gradient_evaluations},
            {"constraints", t.constraint_evaluations},
            {"jacobian", t.jacobian_evaluations},
            {"hessian", t.hessian_evaluations}}}};
}

Json contactSummaries(const GaitResult& r, Json& peaks, Json& mean_grf) {
  Json contacts = Json::array();
  peaks = Json::object();
  const Eigen::Index n = r.time.size();
  Eigen::VectorXd total_x = Eigen::VectorXd::Zero(n), total_y = Eigen::VectorXd::Zero(n);
  Json per_contact = Json::object();
  const double duration = n ? r.time(n - 1) - r.time(0) : 0.0;
  for (const gait::ContactTrajectory& c : r.contacts) {
    Json bodies = Json::array();
    for (const gait::BodyLoad& b : c.body_loads) bodies.push_back(b.body);
    contacts.push_back({{"name", c.name},
                        {"kind", gait::nameOf(c.kind)},
                        {"side", gait::nameOf(c.side)},
                        {"role", gait::nameOf(c.role)},
                        {"bodies", bodies}});
    Eigen::Index at = 0;
    const double peak = n ? c.force.col(1).maxCoeff(&at) : 0.0;
    peaks[c.name] = {
        {"vertical_n", number(peak)},
        {"vertical_bw", number(ratio(peak, r.body_weight_n))},
        {"time_s", n ? r.time(at) : 0.0},
        {"gait_cycle_percent", duration > 0 ? 100.0 * (r.time(at) - r.time(0)) / duration : 0.0}};
    const double mean_y = gait::cycleMean(r.time, c.force.col(1));
    per_contact[c.name] = {{"vertical_n", number(mean_y)},
                           {"vertical_sw", number(ratio(mean_y, r.system_weight_n))}};
    total_x += c.force.col(0);
    total_y += c.force.col(1);
  }
  const double mean_x = gait::cycleMean(r.time, total_x), mean_y = gait::cycleMean(r.time, total_y);
  mean_grf = {{"vertical_n", number(mean_y)},
              {"vertical_sw", number(ratio(mean_y, r.system_weight_n))},
              {"horizontal_n", number(mean_x)},
              {"horizontal_sw", number(ratio(mean_x, r.system_weight_n))},
              {"per_contact", per_contact}};
  return contacts;
}

/// Per joint its peak resultant force [BW] and moment [BW x height] and where in the cycle they occur.
Json jointLoadsJson(const GaitResult& r) {
  Json peaks = Json::object();
  for (const gait::JointLoadPeak& p : gait::jointLoadPeaks(r))
    peaks[p.joint] = {{"force_n", number(p.force_n)},
                      {"force_bw", number(p.force_bw)},
                      {"force_gait_cycle_percent", number(p.force_percent)},
                      {"moment_nm", number(p.moment_nm)},
                      {"moment_bw_height", number(p.moment_bw_height)},
                      {"moment_gait_cycle_percent", number(p.moment_percent)}};
  return {{"file", "joint_loads.sto"},
          {"convention",
           "the load each joint applies to its child body at the joint centre: constraint force and "
           "moment plus the joint's actuator and passive torques (as OpenSim's JointReaction with the "
           "torques as CoordinateActuators); peaks of the resultant force and moment magnitudes"},
          {"body_weight_n", number(r.body_weight_n)},
          {"body_height_m", r.body_height_m > 0.0 ? number(r.body_height_m) : Json(nullptr)},
          {"units",
           {{"force_n", "N"},
            {"force_bw", "body weights (body mass x g, crutches excluded)"},
            {"moment_nm", "N m"},
            {"moment_bw_height", "body weight x body height"},
            {"gait_cycle_percent", "% of the cycle"}}},
          {"peaks", peaks}};
}

/// Per contact its weight bearing (gait/weight_bearing.hpp), in body weights.
Json weightBearingJson(const GaitResult& r) {
  Json out = Json::object();
  for (const gait::ContactBearing& b : gait::weightBearing(r))
    out[b.contact] = {{"role", gait::nameOf(b.role)},
                      {"peak_bw", number(b.peak_bw)},
                      {"mean_stance_bw", number(b.mean_stance_bw)},
                      {"stance_percent", number(b.stance_percent)},
                      {"impulse_bw_s", number(b.impulse_bw_s)},
                      {"impulse_share", number(b.impulse_share)}};
  return out;
}

/// Every table's columns and units, so readers convert without knowing the model.
Json tablesJson(const std::vector<Table>& tables) {
  Json out = Json::object();
  for (const Table& t : tables)
    out[t.stem + t.extension] = {{"in_degrees", t.in_degrees}, {"columns", t.columns}, {"units", t.units}};
  return out;
}

Json physicsChecksJson(const GaitResult& r) {
  Json out = Json::array();
  for (const gait::PhysicsCheck& c : r.physics_checks)
    out.push_back({{"name", c.name},
                   {"meaning", c.meaning},
                   {"value", number(c.value)},
                   {"limit", number(c.limit)},
                   {"unit", c.unit},
                   {"passed", c.passed()}});
  return out;
}

/// Every solve of the run, in order (the direct solve, a continuation's stages).
Json stagesJson(const GaitResult& r) {
  Json out = Json::array();
  for (const gait::SolveStage& s : r.stages)
    out.push_back({{"name", s.name},
                   {"speed", number(s.speed)},
                   {"stride", number(s.stride)},
                   {"injured_foot_max", number(s.injured_foot_max)},
                   {"injured_foot_min", number(s.injured_foot_min)},
                   {"iteration_limit", s.iteration_limit},
                   {"iterations", s.iterations},
                   {"solve_time_s", s.seconds},
                   {"status", s.status},
                   {"success", s.success},
                   {"warm_start", s.warm_start}});
  return out;
}

/// The mesh error estimate: the largest relative error, where it is, and every interval.
Json intervalErrorsArray(const std::vector<nlp::IntervalError>& errors) {
  Json intervals = Json::array();
  for (const nlp::IntervalError& e : errors)
    intervals.push_back({{"interval", e.interval},
                         {"t_start_s", number(e.t_start)},
                         {"t_end_s", number(e.t_end)},
                         {"degree", e.degree},
                         {"relative_error", number(e.relative_error)},
                         {"state", e.worst_state},
                         {"absolute_error", number(e.absolute_error)},
                         {"integrator_steps", e.integrator_steps},
                         {"failure", e.failure}});
  return intervals;
}

Json meshErrorJson(const GaitResult& r) {
  if (r.mesh_errors.empty()) return nullptr;
  const Json intervals = intervalErrorsArray(r.mesh_errors);
  const nlp::IntervalError* worst = &r.mesh_errors.front();
  for (const nlp::IntervalError& e : r.mesh_errors)
    if (e.relative_error > worst->relative_error) worst = &e;
  return {{"method",
           "each interval integrated from its initial state with the model's forward dynamics and contact "
           "laws under the interval's control polynomials (Dormand-Prince 5(4), relative tolerance 1e-9); "
           "relative error = |integrated - collocation state| / (1 + max |state|), over q and q' at the "
           "interval's nodes"},
          {"max_relative_error", number(worst->relative_error)},
          {"worst_interval", worst->interval},
          {"worst_state", worst->worst_state},
          {"worst_absolute_error", number(worst->absolute_error)},
          {"intervals", intervals}};
}

/// The mesh the result lives on (after refinement, not the configured one) and the refinement's passes.
Json meshJson(const GaitResult& r) {
  if (r.ocp.phases.empty()) return nullptr;
  const transcription::Mesh& mesh = r.ocp.phases[0].mesh;
  Json breaks = Json::array();
  for (double b : mesh.breaks) breaks.push_back(number(b));
  Json passes = Json::array();
  for (const nlp::MeshPass& p : r.mesh_passes)
    passes.push_back({{"pass", p.pass},
                      {"intervals", p.intervals},
                      {"collocation_points", p.collocation_points},
                      {"min_degree", p.min_degree},
                      {"max_degree", p.max_degree},
                      {"max_error", number(p.max_error)},
                      {"iterations", p.iterations},
                      {"solve_time_s", p.seconds},
                      {"status", p.status}});
  return {{"intervals", mesh.intervals()},
          {"collocation_points", mesh.collocationPoints()},
          {"breaks", breaks},
          {"degrees", mesh.degrees},
          {"refinement",
           {{"enabled", r.config.mesh.refine},
            {"tolerance", number(r.config.mesh.tolerance)},
            {"stop_reason", r.mesh_refinement},
            {"passes", passes}}}};
}

/// Per coordinate: its bounds and the share of the cycle spent within the margin of each [degrees, %].
Json jointLimitsJson(const GaitResult& r) {
  Json out = Json::object();
  for (const gait::JointLimitTime& j : r.joint_limits)
    out[j.coordinate] = {{"lower_deg", number(j.lower * 180.0 / M_PI)},
                         {"upper_deg", number(j.upper * 180.0 / M_PI)},
                         {"at_lower_percent", number(100.0 * j.at_lower)},
                         {"at_upper_percent", number(100.0 * j.at_upper)},
                         {"at_limit_percent", number(100.0 * j.fraction())}};
  return out;
}

/// What a result folder holds and what it lacks: `files` written, `not_written` left out (with the reason
/// in the warnings).
struct FolderContents {
  std::vector<std::string> files, not_written, warnings;
};

Json resultDocument(const GaitResult& r, const multibody::Model& model, const std::vector<Table>& tables,
                    const FolderContents& contents) {
  Json terms = Json::object();
  for (const transcription::TermValue& t : r.ocp.objective_terms) terms[t.name] = number(t.value);
  Json violations = Json::array();
  for (const nlp::Violation& v : r.ocp.worst_violations)
    violations.push_back({{"name", v.name},
                          {"value", number(v.value)},
                          {"lower", number(v.lower)},
                          {"upper", number(v.upper)},
                          {"violation", number(v.violation)}});
  Json versions = Json::object();
  versions["crutchgait"] = CRUTCHGAIT_VERSION;
  for (const auto& [k, v] : r.versions) versions[k] = v;
  Json peaks, mean_grf;
  const Json contacts = contactSummaries(r, peaks, mean_grf);
  std::vector<std::string> warnings = r.ocp.warnings;
  warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
  warnings.insert(warnings.end(), contents.warnings.begin(), contents.warnings.end());
  Json parameters = Json::object();
  for (const auto& [k, v] : r.ocp.parameters) parameters[k] = number(v);
  const Eigen::Index n = r.time.size();
  return {{"format_version", kResultFormatVersion},
          {"success", r.success()},
          {"status", r.status()},
          {"solver_status", r.ocp.status_text},
          {"solver_converged", r.ocp.success},
          {"iterations", r.totalIterations()},
          {"objective", number(r.ocp.objective)},
          {"objective_terms", terms},
          {"max_violation", number(r.ocp.max_violation)},
          {"solve_time_s", r.totalSolveSeconds()},
          {"stages", stagesJson(r)},
          {"nlp_evaluation_time_s", r.ocp.nlp.timing.nlp_evaluation},
          {"solver_time_s", r.ocp.nlp.timing.solver},
          {"body_weight_n", r.body_weight_n},
          {"system_weight_n", r.system_weight_n},
          {"distance_m", r.distance_m},
          {"duration_s", n ? r.time(n - 1) - r.time(0) : 0.0},
          {"samples", n},
          {"model", model.name()},
          {"contacts", contacts},
          {"peaks", peaks},
          {"mean_grf", mean_grf},
          {"joint_loads", jointLoadsJson(r)},
          {"weight_bearing", weightBearingJson(r)},
          {"physics_checks", physicsChecksJson(r)},
          {"joint_limits", jointLimitsJson(r)},
          {"mesh", meshJson(r)},
          {"mesh_error", meshErrorJson(r)},
          {"parameters", parameters},
          {"worst_violations", violations},
          {"warnings", warnings},
          {"config", configJson(r.config)},
          {"versions", versions},
          {"solver", solverJson(r)},
          {"history", historyJson(r.ocp.nlp.history)},
          {"tables", tablesJson(tables)},
          {"files", contents.files},
          {"not_written", contents.not_written}};
}

/// Writes `text` to a temporary name beside `path` and renames it: a reader never sees a partial file.
void writeFileByRename(const std::string& text, const fs::path& path, const std::string& what) {
  const fs::path partial = path.parent_path() / ("." + path.filename().string() + ".partial");
  io::detail::writeTextFile(text, partial.string(), what);
  std::error_code ec;
  fs::rename(partial, path, ec);
  if (ec)
    throw std::runtime_error("renaming the " + what + " '" + partial.string() + "' to '" + path.string() +
                             "' failed: " + ec.message());
}

/// The CoordinateActuators of model.osim: one per actuated coordinate, its optimal force the run's torque
/// bound; none (and a warning) when the bounds cannot be had (e.g. an MTG file gone since the run).
std::vector<io::OsimActuator> exportedActuators(const GaitResult& r, const multibody::Model& model,
                                                std::vector<std::string>& warnings) {
  std::vector<io::OsimActuator> out;
  try {
    const std::vector<int> actuated = gait::actuatedCoordinates(model);
    const std::vector<double> bounds = gait::actuatedTorqueBounds(r.config, model);
    for (size_t k = 0; k < actuated.size(); ++k)
      out.push_back({model.coordinates()[actuated[k]].name, bounds[k]});
  } catch (const std::exception& e) {
    warnings.push_back(std::string("model.osim and trajectory.sto have no actuators: ") + e.what());
    out.clear();
  }
  return out;
}

std::vector<Table> resultTables(const GaitResult& r, const multibody::Model& model,
                                const std::vector<io::OsimActuator>& actuators) {
  std::vector<Table> tables;
  tables.push_back(coordinatesTable(r, model));
  if (!r.speeds.empty())
    tables.push_back(seriesTable("speeds", r, r.speeds,
                                 [&](const std::string& n) { return coordinateUnit(model, n, 1); }));
  if (!r.accelerations.empty())
    tables.push_back(seriesTable("accelerations", r, r.accelerations,
                                 [&](const std::string& n) { return coordinateUnit(model, n, 2); }));
  if (!r.ocp.phases.empty()) {
    tables.push_back(ocpTable(r, model, true));
    tables.push_back(ocpTable(r, model, false));
  }
  if (!r.speeds.empty()) tables.push_back(trajectoryTable(r, model, actuators));
  tables.push_back(grfTable(r));
  tables.push_back(bodyLoadsTable(r));
  tables.push_back(torquesTable(r, model));
  if (!r.joint_loads.empty()) tables.push_back(seriesTable("joint_loads", r, r.joint_loads, jointLoadUnit));
  if (!r.activations.empty())
    tables.push_back(seriesTable("activations", r, r.activations, [](const std::string&) { return ""; }));
  if (!r.mtg_components.empty())
    tables.push_back(
        seriesTable("mtg_components", r, r.mtg_components, [](const std::string&) { return "N m"; }));
  return tables;
}

}  // namespace

std::string intervalErrorsJson(const std::vector<nlp::IntervalError>& errors) {
  return intervalErrorsArray(errors).dump();
}

std::string resultJson(const GaitResult& result, const std::vector<std::string>& files) {
  const multibody::Model model(result.model);
  FolderContents contents{files, {}, {}};
  const std::vector<Table> tables =
      resultTables(result, model, exportedActuators(result, model, contents.warnings));
  return resultDocument(result, model, tables, contents).dump(2) + "\n";
}

void writeResultFolder(const GaitResult& result, const std::string& dir) {
  const multibody::Model model(result.model);
  FolderContents contents;
  const std::vector<io::OsimActuator> actuators = exportedActuators(result, model, contents.warnings);
  const std::vector<Table> tables = resultTables(result, model, actuators);  // validates before any write
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw std::runtime_error("writeResultFolder: cannot create the folder '" + dir + "': " + ec.message());
  const fs::path root(dir);
  const auto write = [&](const std::string& name, const std::string& text, const std::string& what) {
    writeFileByRename(text, root / name, what);
    contents.files.push_back(name);
  };
  for (const Table& t : tables) {
    write(t.stem + t.extension, storageText(t, result), "OpenSim " + t.stem + " table");
    write(t.stem + ".csv", csvText(t), t.stem + " table (CSV)");
  }
  write("external_loads.xml", externalLoadsXml(result), "OpenSim external loads");
  try {
    write("model.osim", io::modelToOsim(model, actuators), "OpenSim model");
  } catch (const io::ExportError& e) {
    contents.not_written.push_back("model.osim");
    contents.warnings.push_back(std::string("model.osim not written: ") + e.what());
  }
  write("model.toml", io::modelToToml(result.model), "model file");
  write("config.toml", configToToml(result.config), "configuration");
  write(io::kNlpIterateFile, io::nlpIterateCsv(result.ocp.iterate), "NLP iterate (warm starts)");
  contents.files.push_back("result.json");
  writeFileByRename(resultDocument(result, model, tables, contents).dump(2) + "\n", root / "result.json",
                    "result metadata");
}

}  // namespace crutchgait::run
