// The result folder: files, OpenSim headers, columns, values read back by an independent reader, CSV twins,
// the external-loads document, result.json keys and summary figures.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "crutchgait/io/model_file.hpp"
#include "crutchgait/io/osim_export.hpp"
#include "crutchgait/multibody.hpp"
#include "crutchgait/run/config_file.hpp"
#include "crutchgait/run/result_folder.hpp"
#include "crutchgait/testing/scratch_path.hpp"
#include "crutchgait/testing/synthetic_result.hpp"
#include "xml_reader.hpp"

namespace fs = std::filesystem;
using crutchgait::gait::GaitResult;
using namespace crutchgait::io;
using namespace crutchgait::run;
using crutchgait::testing::syntheticGaitResult;
using crutchgait::testing::SyntheticResultOptions;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  REQUIRE_MESSAGE(in.good(), "cannot open " << p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// An OpenSim version-1 storage file: header lines (first = name), key=value pairs, columns, rows.
struct Storage {
  std::string name;
  std::map<std::string, std::string> header;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  int column(const std::string& c) const {
    for (size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == c) return static_cast<int>(i);
    FAIL("no column " << c);
    return -1;
  }
};

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream s(line);
  while (std::getline(s, item, sep)) out.push_back(item);
  return out;
}

Storage readStorage(const fs::path& p) {
  std::istringstream in(slurp(p));
  Storage st;
  std::string line;
  std::getline(in, st.name);
  bool ended = false;
  while (std::getline(in, line)) {
    if (line == "endheader") {
      ended = true;
      break;
    }
    const auto eq = line.find('=');
    REQUIRE_MESSAGE(eq != std::string::npos, "header line without '=': " << line);
    st.header[line.substr(0, eq)] = line.substr(eq + 1);
  }
  REQUIRE(ended);
  std::getline(in, line);
  st.columns = split(line, '\t');
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const std::string& item : split(line, '\t')) row.push_back(std::stod(item));
    REQUIRE(row.size() == st.columns.size());
    st.rows.push_back(row);
  }
  return st;
}

struct Csv {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

Csv readCsv(const fs::path& p) {
  std::istringstream in(slurp(p));
  Csv csv;
  std::string line;
  std::getline(in, line);
  csv.columns = split(line, ',');
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const std::string& item : split(line, ',')) row.push_back(std::stod(item));
    csv.rows.push_back(row);
  }
  return csv;
}

fs::path freshDir(const std::string& name) {
  const fs::path dir = crutchgait::testing::scratchPath("crutchgait_test_result_folder_" + name);
  fs::remove_all(dir);
  return dir;
}

bool isRotation(const crutchgait::multibody::Model& model, const std::string& coordinate) {
  return model.coordinates()[model.coordinateIndex(coordinate)].type ==
         crutchgait::multibody::MotionType::Rotation;
}

}  // namespace

TEST_CASE("the synthetic result is physically consistent: contacts carry the motion, residuals vanish") {
  const GaitResult r = syntheticGaitResult();
  const crutchgait::multibody::Model model(r.model);
  REQUIRE(r.time.size() == 41);
  CHECK(r.residuals.values.cwiseAbs().maxCoeff() < 1e-6);
  // Over one period the mean vertical GRF is the system weight (the speed of the CoM is periodic).
  Eigen::VectorXd fy = Eigen::VectorXd::Zero(r.time.size());
  for (const auto& c : r.contacts) fy += c.force.col(1);
  CHECK(fy.minCoeff() > 0.0);
  CHECK(std::abs(fy.mean() / r.system_weight_n - 1.0) < 0.02);
  CHECK(r.system_weight_n == doctest::Approx(model.totalMass() * 9.80665));
  CHECK(r.body_weight_n < r.system_weight_n);
}

TEST_CASE("writeResultFolder writes every file, with OpenSim headers and the documented columns") {
  const GaitResult r = syntheticGaitResult();
  const crutchgait::multibody::Model model(r.model);
  const fs::path dir = freshDir("files");
  writeResultFolder(r, dir.string());
  for (const char* f : {"coordinates.mot",
                        "coordinates.csv",
                        "speeds.sto",
                        "accelerations.sto",
                        "states.sto",
                        "states.csv",
                        "controls.sto",
                        "controls.csv",
                        "grf.mot",
                        "grf.csv",
                        "torques.sto",
                        "torques.csv",
                        "joint_loads.sto",
                        "joint_loads.csv",
                        "external_loads.mot",
                        "external_loads.csv",
                        "external_loads.xml",
                        "trajectory.sto",
                        "model.osim",
                        "model.toml",
                        "config.toml",
                        "result.json"})
    CHECK_MESSAGE(fs::is_regular_file(dir / f), f);
  CHECK_FALSE(fs::exists(dir / "activations.sto"));  // torque-driven: no MTG

  SUBCASE("coordinates.mot: header, degrees for rotations, the same numbers back") {
    const Storage st = readStorage(dir / "coordinates.mot");
    CHECK(st.name == "coordinates");
    CHECK(st.header.at("version") == "1");
    CHECK(st.header.at("inDegrees") == "yes");
    CHECK(st.header.at("success") == "true");
    CHECK(st.header.at("status") == "optimal");
    CHECK(st.header.at("iterations") == std::to_string(r.ocp.iterations));
    CHECK(std::stod(st.header.at("objective")) == r.ocp.objective);
    REQUIRE(std::stoi(st.header.at("nRows")) == static_cast<int>(st.rows.size()));
    REQUIRE(std::stoi(st.header.at("nColumns")) == static_cast<int>(st.columns.size()));
    REQUIRE(st.rows.size() == static_cast<size_t>(r.time.size()));
    REQUIRE(st.columns.size() == r.coordinates.names.size() + 1);
    CHECK(st.columns[0] == "time");
    for (size_t k = 0; k < st.rows.size(); ++k) {
      CHECK(st.rows[k][0] == r.time(static_cast<Eigen::Index>(k)));
      for (size_t c = 0; c < r.coordinates.names.size(); ++c) {
        const std::string& name = r.coordinates.names[c];
        CHECK(st.columns[c + 1] == name);
        const double expected =
            r.coordinates.values(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(c));
        if (isRotation(model, name))
          CHECK(st.rows[k][c + 1] * kPi / 180.0 == doctest::Approx(expected).epsilon(1e-13));
        else
          CHECK(st.rows[k][c + 1] == expected);
      }
    }
  }

  SUBCASE("states/controls .sto are SI with the OCP's names") {
    const Storage states = readStorage(dir / "states.sto");
    CHECK(states.header.at("inDegrees") == "no");
    CHECK(states.header.at("status") == "optimal");
    const auto& phase = r.ocp.phases.front();
    REQUIRE(states.columns.size() == phase.state_names.size() + 1);
    for (size_t c = 0; c < phase.state_names.size(); ++c)
      CHECK(states.columns[c + 1] == phase.state_names[c]);
    CHECK(states.rows[7][3] == phase.states(7, 2));
    const Storage controls = readStorage(dir / "controls.sto");
    REQUIRE(controls.rows.size() == static_cast<size_t>(phase.control_time.size()));
    CHECK(controls.rows[4][0] == phase.control_time(4));
    CHECK(controls.rows[4][2] == phase.controls(4, 1));
  }

  SUBCASE("trajectory.sto: a MocoTrajectory of OpenSim state paths and actuator controls") {
    const Storage st = readStorage(dir / "trajectory.sto");
    const size_t nq = r.coordinates.names.size(), na = r.joint_torques_actuator.names.size();
    CHECK(st.header.at("num_states") == std::to_string(2 * nq));
    CHECK(st.header.at("num_controls") == std::to_string(na));
    for (const char* key : {"num_multipliers", "num_derivatives", "num_slacks", "num_parameters"})
      CHECK(st.header.at(key) == "0");
    CHECK(st.header.at("inDegrees") == "no");
    REQUIRE(st.columns.size() == 1 + 2 * nq + na);
    REQUIRE(st.rows.size() == static_cast<size_t>(r.time.size()));
    const int knee = r.coordinates.column("knee_angle_r");
    const int value = st.column(crutchgait::io::osimStatePath(model, "knee_angle_r", "value"));
    const int speed = st.column(crutchgait::io::osimStatePath(model, "knee_angle_r", "speed"));
    CHECK(value == 1 + knee);
    CHECK(st.rows[9][value] == r.coordinates.values(9, knee));
    CHECK(st.rows[9][speed] == r.speeds.values(9, r.speeds.column("knee_angle_r")));
    const int control = st.column("/forceset/knee_angle_r_actuator");
    const double torque = r.joint_torques_actuator.values(9, r.joint_torques_actuator.column("knee_angle_r"));
    CHECK(st.rows[9][control] == doctest::Approx(torque / r.config.actuation.max_torque).epsilon(1e-15));
  }

  SUBCASE("grf.mot: OpenSim external-load columns per contact, exact values") {
    const Storage st = readStorage(dir / "grf.mot");
    REQUIRE(st.columns.size() == 1 + 9 * r.contacts.size());
    for (const auto& c : r.contacts) {
      const char* axes = "xyz";
      for (int a = 0; a < 3; ++a) {
        const int v = st.column(c.name + "_force_v" + axes[a]);
        const int p = st.column(c.name + "_force_p" + axes[a]);
        const int t = st.column(c.name + "_torque_" + std::string(1, axes[a]));
        for (size_t k = 0; k < st.rows.size(); ++k) {
          CHECK(st.rows[k][v] == c.force(static_cast<Eigen::Index>(k), a));
          CHECK(st.rows[k][p] == c.point(static_cast<Eigen::Index>(k), a));
          CHECK(st.rows[k][t] == c.torque(static_cast<Eigen::Index>(k), a));
        }
      }
    }
  }

  SUBCASE("torques.sto: inverse dynamics, actuators and residuals") {
    const Storage st = readStorage(dir / "torques.sto");
    CHECK(st.columns.size() == 1 + r.joint_torques_id.names.size() + r.joint_torques_actuator.names.size() +
                                   r.residuals.names.size());
    const int knee = st.column("knee_angle_r_id");
    const int col = r.joint_torques_id.column("knee_angle_r");
    CHECK(st.rows[10][knee] == r.joint_torques_id.values(10, col));
    st.column("knee_angle_r_actuator");
    st.column("pelvis_tilt_residual");
  }

  SUBCASE("joint_loads.sto: every joint in the child's frame and in ground, OpenSim JointReaction names") {
    const Storage st = readStorage(dir / "joint_loads.sto");
    CHECK(st.columns.size() == 1 + 18 * model.joints().size());
    CHECK(st.columns[1] == "ground_pelvis_on_pelvis_in_pelvis_fx");
    const int fy = st.column("shoulder_r_on_humerus_r_in_ground_fy");
    CHECK(st.rows[7][fy] ==
          r.joint_loads.values(7, r.joint_loads.column("shoulder_r_on_humerus_r_in_ground_fy")));
    st.column("crutch_grip_l_on_crutch_l_in_crutch_l_mz");
    st.column("back_on_torso_in_torso_px");
    const auto j = nlohmann::json::parse(slurp(dir / "result.json"));
    const auto& units = j["tables"]["joint_loads.sto"]["units"];
    CHECK(units[fy] == "N");
    CHECK(units[fy + 3] == "N m");
    CHECK(units[fy + 6] == "m");
    // Peaks: the largest resultant over the rows, in body weights and body weight x height.
    const auto& knee = j["joint_loads"]["peaks"]["knee_r"];
    const int fx = r.joint_loads.column("knee_r_on_tibia_r_in_ground_fx");
    const double largest = r.joint_loads.values.middleCols<3>(fx).rowwise().norm().maxCoeff();
    CHECK(knee["force_n"].get<double>() == largest);
    CHECK(knee["force_bw"].get<double>() == doctest::Approx(largest / r.body_weight_n).epsilon(1e-14));
    const double moment = r.joint_loads.values.middleCols<3>(fx + 3).rowwise().norm().maxCoeff();
    CHECK(knee["moment_bw_height"].get<double>() ==
          doctest::Approx(moment / (r.body_weight_n * r.body_height_m)).epsilon(1e-14));
    CHECK(knee["force_gait_cycle_percent"].get<double>() >= 0.0);
    CHECK(knee["moment_gait_cycle_percent"].get<double>() <= 100.0);
    CHECK(j["joint_loads"]["body_height_m"] == r.body_height_m);
    CHECK(largest > 0.1 * r.body_weight_n);  // the synthetic motion loads the knee: the check is not vacuous
  }

  SUBCASE("CSV twins: the same numbers, units in the column names") {
    const Storage mot = readStorage(dir / "coordinates.mot");
    const Csv csv = readCsv(dir / "coordinates.csv");
    CHECK(csv.columns[0] == "time_s");
    CHECK(csv.columns[1 + r.coordinates.column("pelvis_tx")] == "pelvis_tx_m");
    CHECK(csv.columns[1 + r.coordinates.column("hip_flexion_r")] == "hip_flexion_r_deg");
    CHECK(csv.rows == mot.rows);
    const Csv grf = readCsv(dir / "grf.csv");
    CHECK(grf.columns[1] == "foot_r_force_vx_N");
    CHECK(grf.columns[7] == "foot_r_torque_x_Nm");
    const Csv speeds = readCsv(dir / "speeds.csv");
    CHECK(speeds.columns[1 + r.speeds.column("knee_angle_r")] == "knee_angle_r_rad_per_s");
  }

  SUBCASE("external_loads.xml applies one ground-expressed force per loaded body, named after it") {
    const auto doc = crutchgait::testing::XmlReader::parse(slurp(dir / "external_loads.xml"));
    const auto& loads = doc->one("ExternalLoads");
    CHECK(loads.one("datafile").text == "external_loads.mot");
    const auto forces = loads.one("objects").all("ExternalForce");
    REQUIRE(forces.size() == r.contacts.size());  // one body per synthetic contact
    std::map<std::string, std::string> body;
    for (const auto* f : forces) {
      body[f->attribute("name")] = f->one("applied_to_body").text;
      CHECK(f->one("force_expressed_in_body").text == "ground");
      CHECK(f->one("point_expressed_in_body").text == "ground");
      CHECK(f->one("force_identifier").text == f->attribute("name") + "_force_v");
      CHECK(f->one("point_identifier").text == f->attribute("name") + "_force_p");
      CHECK(f->one("torque_identifier").text == f->attribute("name") + "_torque_");
    }
    for (const auto& [name, b] : body) CHECK((name == b && model.hasBody(b)));
    CHECK(body.count("crutch_l"));
    const Csv table = readCsv(dir / "external_loads.csv");
    CHECK(table.columns[1] == r.contacts[0].body_loads[0].body + "_force_vx_N");
  }

  SUBCASE("the model files and config read back") {
    CHECK(readModelFile((dir / "model.toml").string()).name == r.model.name);
    const auto doc = crutchgait::testing::XmlReader::parse(slurp(dir / "model.osim"));
    CHECK(doc->name == "OpenSimDocument");
    CHECK(configToToml(readConfigFile((dir / "config.toml").string())) == configToToml(r.config));
  }

  SUBCASE("result.json: the required keys and summary figures") {
    const auto j = nlohmann::json::parse(slurp(dir / "result.json"));
    for (const char* key : {"format_version", "success",         "status",       "iterations",
                            "objective",      "objective_terms", "solve_time_s", "nlp_evaluation_time_s",
                            "body_weight_n",  "system_weight_n", "distance_m",   "config",
                            "versions",       "solver",          "history",      "worst_violations",
                            "peaks",          "mean_grf",        "joint_loads",  "files",
                            "contacts",       "tables",          "not_written"})
      CHECK_MESSAGE(j.contains(key), key);
    CHECK(j["format_version"] == kResultFormatVersion);
    CHECK(j["success"] == true);
    CHECK(j["status"] == "optimal");
    CHECK(j["not_written"] == nlohmann::json::array());
    CHECK(j["iterations"] == r.ocp.iterations);
    double terms = 0.0;
    for (const auto& [name, value] : j["objective_terms"].items()) terms += value.get<double>();
    CHECK(terms == doctest::Approx(j["objective"].get<double>()).epsilon(1e-12));
    CHECK(j["config"]["gait"]["stride"] == r.config.gait.stride);
    CHECK(j["config"]["actuation"]["type"] == crutchgait::gait::nameOf(r.config.actuation.type));
    CHECK(j["versions"]["crutchgait"] == CRUTCHGAIT_VERSION);
    CHECK(j["solver"]["linear_solver"] == "mumps");
    REQUIRE(j["history"].size() == r.ocp.nlp.history.size());
    CHECK(j["history"][5]["restoration"] == true);
    CHECK(j["history"][3]["inf_pr"] == r.ocp.nlp.history[3].primal_infeasibility);
    for (const char* key : {"iteration", "objective", "inf_pr", "inf_du", "mu", "alpha_pr", "alpha_du",
                            "regularization", "restoration"})
      CHECK_MESSAGE(j["history"][0].contains(key), key);
    REQUIRE(j["worst_violations"].size() == r.ocp.worst_violations.size());
    CHECK(j["worst_violations"][0]["name"] == r.ocp.worst_violations[0].name);
    for (const auto& c : r.contacts) {
      const double peak = c.force.col(1).maxCoeff();
      CHECK(j["peaks"][c.name]["vertical_n"] == peak);
      CHECK(j["peaks"][c.name]["vertical_bw"].get<double>() == doctest::Approx(peak / r.body_weight_n));
    }
    // Mean GRF over the cycle: vertical = system weight, horizontal = 0 (the CoM motion is periodic).
    CHECK(std::abs(j["mean_grf"]["vertical_sw"].get<double>() - 1.0) < 0.01);
    CHECK(std::abs(j["mean_grf"]["horizontal_sw"].get<double>()) < 0.01);
    // Every listed file exists and every file is listed (no temporary file is left behind).
    std::set<std::string> listed;
    for (const auto& f : j["files"]) listed.insert(f.get<std::string>());
    for (const auto& entry : fs::directory_iterator(dir))
      CHECK_MESSAGE(listed.count(entry.path().filename()), entry.path());
    for (const auto& f : listed) CHECK_MESSAGE(fs::exists(dir / f), f);
    CHECK(j["tables"]["coordinates.mot"]["units"][1 + r.coordinates.column("hip_flexion_r")] == "deg");
  }
  fs::remove_all(dir);
}

TEST_CASE("an MTG result has activations and torque components; a failed one says so in every header") {
  SyntheticResultOptions options;
  options.mtg = true;
  options.success = false;
  const GaitResult r = syntheticGaitResult(options);
  const fs::path dir = freshDir("mtg");
  writeResultFolder(r, dir.string());
  const Storage act = readStorage(dir / "activations.sto");
  REQUIRE(act.columns.size() == r.activations.names.size() + 1);
  CHECK(act.columns[1] == r.activations.names[0]);
  CHECK(act.rows[3][2] == r.activations.values(3, 1));
  CHECK(fs::exists(dir / "mtg_components.sto"));
  for (const char* f : {"coordinates.mot", "states.sto", "controls.sto", "grf.mot", "torques.sto"}) {
    const Storage st = readStorage(dir / f);
    CHECK_MESSAGE(st.header.at("success") == "false", f);
    CHECK_MESSAGE(st.header.at("status") == "maximum iterations", f);
  }
  const auto j = nlohmann::json::parse(slurp(dir / "result.json"));
  CHECK(j["success"] == false);
  CHECK(j["config"]["actuation"]["type"] == "mtg");
  fs::remove_all(dir);
}

TEST_CASE("a converged but unphysical result is no success, in every header and in result.json") {
  GaitResult r = syntheticGaitResult();
  r.physics_checks = {{"no_adhesion", "largest pulling vertical force", 3.0, 1.0, "N"},
                      {"vertical_grf_balance", "mean vertical GRF minus weight", 0.0, 0.01, "BW"}};
  r.joint_limits = {{"ankle_angle_r", -0.8, 0.5, 0.0, 0.6}};
  r.warnings = {"ankle_angle_r is within 1 deg of a range limit for 60 % of the cycle"};
  const fs::path dir = freshDir("unphysical");
  writeResultFolder(r, dir.string());
  const Storage st = readStorage(dir / "torques.sto");
  CHECK(st.header.at("success") == "false");
  CHECK(st.header.at("status") == "converged but unphysical (optimal; failed: no_adhesion)");
  const auto j = nlohmann::json::parse(slurp(dir / "result.json"));
  CHECK(j["success"] == false);
  CHECK(j["solver_status"] == "optimal");
  CHECK(j["solver_converged"] == true);
  CHECK(j["status"] == r.status());
  CHECK(j["joint_limits"]["ankle_angle_r"]["at_upper_percent"] == doctest::Approx(60.0));
  bool warned = false;
  for (const auto& w : j["warnings"]) warned |= w.get<std::string>().find("ankle_angle_r") == 0;
  CHECK(warned);
}

TEST_CASE("phase junctions are written once so OpenSim sees strictly increasing time") {
  GaitResult r = syntheticGaitResult();
  const Eigen::Index n = r.time.size();
  // Duplicate the middle node as a two-phase result would.
  const auto duplicate = [n](const Eigen::MatrixXd& m) {
    Eigen::MatrixXd out(n + 1, m.cols());
    out << m.topRows(n / 2 + 1), m.bottomRows(n - n / 2);
    return out;
  };
  r.time = duplicate(r.time);
  for (auto* s : {&r.coordinates, &r.speeds, &r.accelerations, &r.joint_torques_id, &r.joint_torques_actuator,
                  &r.residuals, &r.joint_loads})
    s->values = duplicate(s->values);
  for (auto& c : r.contacts) {
    c.force = duplicate(c.force), c.point = duplicate(c.point), c.torque = duplicate(c.torque);
    for (auto& b : c.body_loads)
      b.force = duplicate(b.force), b.point = duplicate(b.point), b.torque = duplicate(b.torque);
  }
  const fs::path dir = freshDir("junction");
  writeResultFolder(r, dir.string());
  const Storage st = readStorage(dir / "coordinates.mot");
  REQUIRE(st.rows.size() == static_cast<size_t>(n));
  for (size_t k = 1; k < st.rows.size(); ++k) CHECK(st.rows[k][0] > st.rows[k - 1][0]);
  fs::remove_all(dir);
}

TEST_CASE("mismatched trajectories are rejected before anything is written, naming the table") {
  GaitResult r = syntheticGaitResult();
  r.joint_torques_id.values.conservativeResize(r.time.size() - 1, Eigen::NoChange);
  const fs::path dir = freshDir("bad");
  CHECK_THROWS_WITH_AS(
      writeResultFolder(r, dir.string()),
      "writeResultFolder: joint_torques_id has 40 rows, expected 41 (one per entry of result.time)",
      std::invalid_argument);
  CHECK_FALSE(fs::exists(dir));
}
