// The crutch-gait problem: schedule and mesh, the contact set, the parametric guess against the schedule,
// exact derivatives of the whole transcribed problem against finite differences, and a short solve that
// still returns a complete result.
#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <set>
#include <type_traits>

#include "crutchgait/gait/guess.hpp"
#include "crutchgait/gait/problem.hpp"
#include "crutchgait/gait/solve.hpp"
#include "crutchgait/multibody.hpp"
#include "crutchgait/nlp/derivative_check.hpp"
#include "crutchgait/run/config_file.hpp"
#include "crutchgait/transcription/transcription.hpp"
#include "crutchgait/user_error.hpp"

using namespace crutchgait;
using gait::GaitConfig;

namespace {

GaitConfig config(const std::string& text) {
  return run::parseConfigToml(text, "test.toml");
}

/// The central half of a swing window.
bool midSwing(const std::vector<gait::Window>& windows, double s) {
  for (const gait::Window& w : windows) {
    const double u = (s - w.start) / (w.end - w.start);
    if (u > 0.25 && u < 0.75) return true;
  }
  return false;
}

/// The central half of the stance between two swings (the stance wraps around the cycle's end).
bool midStance(const std::vector<gait::Window>& windows, double s) {
  for (const gait::Window& w : windows) {
    const double length = 1.0 - (w.end - w.start);
    const double u = std::fmod(s - w.end + 1.0, 1.0) / length;
    if (length > 0.0 && u > 0.25 && u < 0.75) return true;
  }
  return false;
}

bool isBreak(const transcription::Mesh& mesh, double s) {
  for (double b : mesh.breaks)
    if (std::abs(b - s) < 1e-12) return true;
  return false;
}

}  // namespace

/// Every registered pattern's name, as a configuration file writes it.
std::vector<std::string> patternNames() {
  return gait::choiceNames<gait::Pattern>();
}

TEST_CASE("every schedule edge is a mesh break and the intervals add up") {
  for (const gait::GaitPattern* pattern : gait::registeredPatterns())
    for (gait::Side side : {gait::Side::Right, gait::Side::Left}) {
      CAPTURE(pattern->name());
      const std::vector<double> edges = pattern->schedule(side).edges(pattern->meshWindows());
      const transcription::Mesh mesh = gait::scheduleMesh(edges, 50, 3);
      CHECK(mesh.intervals() == 50);
      for (double e : edges) CHECK(isBreak(mesh, e));
    }
  const auto& three_point = gait::patternOf(gait::Pattern::ThreePoint);
  CHECK_THROWS_WITH_AS(
      gait::scheduleMesh(three_point.schedule(gait::Side::Right).edges(), 3, 3),
      "mesh.intervals: value 3: expected at least the 5 segments of the pattern's contact schedule",
      UserError);
}

TEST_CASE("every choice has one name, and names read back to their values") {
  for (const std::string& name : patternNames())
    CHECK(gait::nameOf(*gait::choiceNamed<gait::Pattern>(name)) == name);
  for (const std::string& name : gait::choiceNames<gait::Actuation>())
    CHECK(gait::nameOf(*gait::choiceNamed<gait::Actuation>(name)) == name);
  CHECK(gait::choiceNames<gait::Actuation>() == std::vector<std::string>{"torque_tau", "torque_jerk", "mtg"});
  CHECK(gait::patternOf(gait::Pattern::SwingThrough).name() == "swing-through");
  CHECK_FALSE(gait::choiceNamed<gait::Pattern>("three_point"));
  CHECK(gait::nameOf(static_cast<gait::Actuation>(17)) == "<invalid>");
}

TEST_CASE("a configuration built in C++ with a value outside a choice table is an error, not a default") {
  GaitConfig c = config("[mesh]\nintervals = 8\n");
  c.actuation.type = static_cast<gait::Actuation>(7);
  CHECK_THROWS_WITH_AS(gait::buildGaitProblem(c), doctest::Contains("actuation.type: value 7"), UserError);
  c = config("[mesh]\nintervals = 8\n");
  c.gait.pattern = static_cast<gait::Pattern>(-1);
  CHECK_THROWS_WITH_AS(gait::buildGaitProblem(c), doctest::Contains("gait.pattern: value -1"), UserError);
}

TEST_CASE("a built problem cannot be copied or moved: its node functions hold its address") {
  static_assert(!std::is_copy_constructible_v<gait::GaitProblem>);
  static_assert(!std::is_move_constructible_v<gait::GaitProblem>);
  static_assert(!std::is_copy_assignable_v<gait::GaitProblem>);
}

TEST_CASE("a path-constraint group writes only its own rows") {
  gait::VectorAD rows = gait::VectorAD::Zero(5);
  const gait::OutputSlice slice = gait::OutputSlice(rows, "path", nullptr).segment(2, 2);
  slice[1] = gait::AD(3.0);
  CHECK(CppAD::Value(rows[3]) == 3.0);
  CHECK_THROWS_AS(slice[2], std::logic_error);
  CHECK_THROWS_AS(slice[-1], std::logic_error);
}

TEST_CASE("the static weight split carries the whole system weight at every instant") {
  for (const std::string& pattern : patternNames()) {
    CAPTURE(pattern);
    const auto problem = gait::buildGaitProblem(
        config(std::string("[gait]\npattern = \"") + pattern + "\"\n[mesh]\nintervals = 10\n"));
    for (double s = 0.0; s <= 1.0; s += 0.01)
      CHECK(gait::staticWeightSplit(*problem, s).sum() ==
            doctest::Approx(problem->system_weight).epsilon(1e-12));
  }
}

TEST_CASE("the parametric guess follows the contact schedule") {
  for (const std::string& pattern : patternNames()) {
    CAPTURE(pattern);
    const auto g = gait::buildGaitProblem(
        config(std::string("[gait]\npattern = \"") + pattern + "\"\n[mesh]\nintervals = 10\n"));
    const gait::CycleMotion motion = gait::parametricMotion(*g);
    const multibody::Model& m = *g->model;
    multibody::Data<double> data(m);
    for (int k = 0; k < motion.s.size(); ++k) {
      multibody::forwardKinematics<double>(m, data, motion.q.row(k).transpose());
      for (const gait::Contact& c : g->contacts.contacts) {
        const bool swing = g->schedule.inSwing(c.limb, motion.s[k]);
        double lowest = 1e9;
        for (const gait::ContactSphere& sphere : c.spheres) {
          const double bottom = multibody::pointPosition<double>(m, data, sphere.point).y() - sphere.radius;
          lowest = std::min(lowest, bottom);
          CHECK(bottom > -0.05);  // never more than centimetres into the ground
        }
        if (!g->schedule.bearsWeight(c.limb))
          CHECK(lowest > 0.02);  // the non-weight-bearing foot stays well clear of the ground
        else if (swing && midSwing(g->schedule.swing(c.limb), motion.s[k]))
          CHECK(lowest > 0.015);  // mid-swing the contact clears the ground (lift-off and landing are ramps)
        else if (!swing && midStance(g->schedule.swing(c.limb), motion.s[k]))
          CHECK(lowest <
                1e-9);  // mid-stance the contact is on the ground (at lift-off the leg may not reach)
      }
    }
    // One cycle later everything is where it started, one stride ahead. Less exactly so for crutches that
    // move on their own (four- and two-point): the inverse kinematics, continued from sample to sample, may
    // end the cycle with the arms on the other elbow branch and the legs within 1e-3 rad; the solver's
    // periodicity constraints close the gap.
    const int tx = m.coordinateIndex("pelvis_tx");
    const Eigen::RowVectorXd first = motion.q.row(0), last = motion.q.row(motion.q.rows() - 1);
    CHECK(last[tx] - first[tx] == doctest::Approx(g->config.gait.stride));
    const bool paired = g->schedule.crutchesPaired();
    for (int i = 0; i < m.nq(); ++i) {
      const std::string& name = m.coordinates()[i].name;
      const bool arm = name.rfind("arm_", 0) == 0 || name.rfind("elbow_", 0) == 0;
      if (i != tx && (paired || !arm))
        CHECK(last[i] == doctest::Approx(first[i]).epsilon(paired ? 1e-6 : 1e-3).scale(1.0));
    }
  }
}

TEST_CASE("every configuration builds: variables and constraints are named and counted") {
  for (const char* dimension : {"2d", "2.5d", "3d"})
    for (const char* actuation : {"torque_tau", "torque_jerk", "mtg"})
      for (const std::string& pattern : patternNames()) {
        CAPTURE(dimension);
        CAPTURE(actuation);
        CAPTURE(pattern);
        const auto g = gait::buildGaitProblem(
            config(std::string("[model]\ndimension = \"") + dimension + "\"\n[actuation]\ntype = \"" +
                   actuation + "\"\n[gait]\npattern = \"" + pattern + "\"\n[mesh]\nintervals = 10\n"));
        const ocp::Phase& phase = g->ocp.phase(0);
        CHECK(static_cast<int>(phase.states().size()) == g->layout.states);
        CHECK(static_cast<int>(phase.controls().size()) == g->layout.controls);
        std::set<std::string> names;
        for (const auto& v : phase.states()) names.insert(v.name);
        for (const auto& v : phase.controls()) names.insert(v.name);
        CHECK(names.size() == phase.states().size() + phase.controls().size());
        CHECK(g->actuated.size() + g->root.size() == static_cast<size_t>(g->model->nq()));
        CHECK(phase.pathConstraintIndex("dynamics_knee_angle_r") >= 0);
        CHECK(phase.pathConstraintIndex("residual_pelvis_ty") >= 0);
      }
}

TEST_CASE("GRF as controls: horizontal GRF controls tied to the contact model, which the guess satisfies") {
  for (const char* dimension : {"2d", "2.5d", "3d"}) {
    CAPTURE(dimension);
    const bool planar = std::string(dimension) == "2d";  // 2.5D arms move the crutches laterally
    const auto g =
        gait::buildGaitProblem(config(std::string("[model]\ndimension = \"") + dimension +
                                      "\"\n[contact]\ngrf = \"controls\"\n[mesh]\nintervals = 8\n"));
    const ocp::Phase& phase = g->ocp.phase(0);
    CHECK(g->layout.grf_x.has_value());
    CHECK(g->layout.grf_z.has_value() == !planar);
    const auto has = [](const auto& list, const std::string& name) {
      return std::any_of(list.begin(), list.end(), [&](const auto& v) { return v.name == name; });
    };
    for (const auto& c : g->contacts.contacts) {
      CHECK(has(phase.controls(), c.name + "_fx"));
      CHECK(has(phase.controls(), c.name + "_fz") == !planar);
      CHECK(has(phase.pathConstraints(), "grf_x_" + c.name));
      CHECK(has(phase.pathConstraints(), "grf_z_" + c.name) == !planar);
    }
    // The guess takes the horizontal controls from the contact model at its samples: on the mesh nodes
    // (interpolated) their constraints nearly hold.
    transcription::TranscriptionOptions options;
    options.scaling = g->scaling;
    transcription::Transcription nlp(g->ocp, {g->mesh}, g->guess, options);
    Eigen::VectorXd values(nlp.constraintCount());
    nlp.constraints(nlp.initialPoint().data(), values.data());
    const int M = nlp.collocationPoints(0);
    for (const auto& c : g->contacts.contacts)
      for (int j = 0; j < M; ++j)
        CHECK(std::abs(values[nlp.pathConstraint(0, j, phase.pathConstraintIndex("grf_x_" + c.name))]) <
              0.01 * g->body_weight);
  }
  // The model formulation has none of them.
  const auto model = gait::buildGaitProblem(config("[mesh]\nintervals = 8\n"));
  CHECK_FALSE(model->layout.grf_x.has_value());
  for (const auto& u : model->ocp.phase(0).controls()) CHECK(u.name.find("_fx") == std::string::npos);
}

TEST_CASE("exact derivatives of the transcribed gait problem agree with finite differences") {
  for (const char* variant : {"torque_tau", "mtg", "torque_tau\"\n[contact]\ngrf = \"controls"}) {
    CAPTURE(variant);
    const auto g = gait::buildGaitProblem(
        config(std::string("[actuation]\ntype = \"") + variant + "\"\n[mesh]\nintervals = 5\ndegree = 2\n"));
    transcription::TranscriptionOptions options;
    options.scaling = g->scaling;
    transcription::Transcription nlp(g->ocp, {g->mesh}, g->guess, options);
    nlp::DerivativeCheckOptions check;
    check.tolerance = 2e-4;
    const nlp::DerivativeCheckReport report = nlp::checkDerivatives(nlp, {}, check);
    INFO(report.format());
    CHECK(report.passed());
    CHECK(report.checked_entries > 1000);
  }
}

TEST_CASE("every objective term is non-negative at any point, adhesive contacts included") {
  // All weights on, at random iterates within the variable bounds (whose contacts press, pull or float).
  const auto g =
      gait::buildGaitProblem(config("[mesh]\nintervals = 6\n[objective]\njoint_power = 1.0\njerk = 1.0\n"));
  transcription::TranscriptionOptions options;
  options.scaling = g->scaling;
  transcription::Transcription nlp(g->ocp, {g->mesh}, g->guess, options);
  const Eigen::VectorXd start = nlp.initialPoint();
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd x = start;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      const double lo = nlp.variableLower()[i], up = nlp.variableUpper()[i];
      const double spread = 0.2 * std::max(1.0, std::abs(start[i]));
      x[i] = std::clamp(start[i] + spread * unit(random), lo, up);
    }
    for (const auto& term : nlp.objectiveTerms(x.data())) {
      CAPTURE(term.name);
      CHECK(term.value >= 0.0);
    }
  }
}

TEST_CASE("a solve stopped early still returns a complete, named result") {
  const GaitConfig c = config("[mesh]\nintervals = 6\n[solver]\nmax_iterations = 3\n");
  const gait::GaitResult r = gait::solveGait(c);
  CHECK(r.ocp.status_text == "maximum iterations");
  CHECK_FALSE(r.success());
  CHECK(r.ocp.iterations == 3);
  CHECK(r.ocp.nlp.history.size() == 4);  // iteration 0 and three more
  CHECK(r.time.size() == r.coordinates.values.rows());
  CHECK(r.coordinates.column("knee_angle_r") >= 0);
  CHECK(r.contacts.size() == 4);
  CHECK(r.body_weight_n == doctest::Approx(60.0 * 9.80665));
  CHECK(r.system_weight_n == doctest::Approx(61.0 * 9.80665));
  CHECK(r.time[r.time.size() - 1] == doctest::Approx(c.gait.stride / c.gait.speed));
  CHECK(r.versions.at("ipopt") == "3.11.9");
}
