// Passive limit torques and damping: file values against PredSim's table (Falisse et al. 2019 after
// Anderson & Pandy 2001, docs/sources.md), sign and stiffness sanity in OpenSim conventions, derivatives
// through CppAD, file errors.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "crutchgait/biomech/parameter_file.hpp"
#include "crutchgait/biomech/passive_torque.hpp"
#include "crutchgait/testing/scratch_path.hpp"
#include "derivative_check.hpp"

using namespace crutchgait::biomech;
using crutchgait::testing::checkDerivatives;
using crutchgait::testing::DerivativeTolerance;

namespace {

const std::string kLimitsFile = std::string(CRUTCHGAIT_MODELS_DIR) + "/mtg/passive_limits_predsim.toml";

struct LiteratureRow {
  const char* coordinate;
  double k1, k2, k3, k4, lower, upper;
};
// PredSim default_coord_lim_torq_coeff.csv (Falisse et al. 2019 after Anderson & Pandy 2001).
const LiteratureRow kRows[] = {
    {"hip_flexion", -2.44, 5.05, 1.51, -21.88, -0.6981, 1.81},
    {"hip_adduction", -0.03, 14.94, 0.03, -14.94, -0.5, 0.5},
    {"hip_rotation", -0.03, 14.94, 0.03, -14.94, -0.92, 0.92},
    {"knee_angle", -6.09, 33.94, 11.03, -11.33, -2.4, 0.13},
    {"ankle_angle", -2.03, 38.11, 0.18, -12.12, -0.74, 0.52},
    {"subtalar_angle", -60.21, 16.32, 60.21, -16.32, -0.65, 0.65},
    {"mtp_angle", -0.9, 14.87, 0.18, -70.08, 0.0, 1.13446},
    {"lumbar_extension", -0.35, 30.72, 0.25, -20.36, -0.5236, 0.17},
    {"lumbar_bending", -0.25, 20.36, 0.25, -20.36, -0.3491, 0.3491},
    {"lumbar_rotation", -0.25, 20.36, 0.25, -20.36, -0.3491, 0.3491},
};

std::string errorOf(const std::string& text, const std::string& name) {
  const auto path = crutchgait::testing::scratchPath("crutchgait_test_passive_" + name + ".toml");
  std::ofstream(path) << text;
  try {
    loadPassiveLimitSet(path.string());
  } catch (const crutchgait::UserError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("the shipped limit set holds the PredSim coefficients, damping 0.1") {
  const PassiveLimitSet set = loadPassiveLimitSet(kLimitsFile);
  CHECK(set.damping == doctest::Approx(0.1));
  CHECK(set.coordinates.size() == std::size(kRows));
  for (const auto& r : kRows) {
    CAPTURE(r.coordinate);
    const PassiveLimitParameters* p = set.find(std::string(r.coordinate) + "_l");
    REQUIRE(p != nullptr);
    CHECK(p->k1 == r.k1);
    CHECK(p->k2 == r.k2);
    CHECK(p->k3 == r.k3);
    CHECK(p->k4 == r.k4);
    CHECK(p->theta_lower == r.lower);
    CHECK(p->theta_upper == r.upper);
  }
  CHECK(set.find("lumbar_extension") != nullptr);
  CHECK(set.find("elbow_flex_r") == nullptr);
}

TEST_CASE("limit torques push back past each limit, are negligible mid-range and always stiffening") {
  const PassiveLimitSet set = loadPassiveLimitSet(kLimitsFile);
  for (const auto& [name, p] : set.coordinates) {
    CAPTURE(name);
    const double mid = 0.5 * (p.theta_lower + p.theta_upper);
    CHECK(std::abs(passiveLimitTorque(p, mid)) < 0.05);
    CHECK(passiveLimitTorque(p, p.theta_upper + 0.1) < -0.1);
    CHECK(passiveLimitTorque(p, p.theta_lower - 0.1) > 0.1);
    // At each limit the torque equals that limit's coefficient (the other term is negligible there).
    CHECK(passiveLimitTorque(p, p.theta_upper) == doctest::Approx(p.k1).epsilon(0.02));
    CHECK(passiveLimitTorque(p, p.theta_lower) == doctest::Approx(p.k3).epsilon(0.02));
    // dτ/dq < 0 everywhere: a passive spring never destabilises.
    for (double q = p.theta_lower - 0.3; q < p.theta_upper + 0.3; q += 0.01) {
      CHECK(passiveLimitTorque(p, q + 1e-3) < passiveLimitTorque(p, q));
    }
  }
  // Knee hyperextended by 0.1 rad beyond 0.13 rad: −6.09·e^{3.394} N·m toward flexion.
  const PassiveLimitParameters& knee = *set.find("knee_angle_r");
  CHECK(passiveLimitTorque(knee, 0.23) == doctest::Approx(-6.09 * std::exp(3.394)).epsilon(1e-6));
}

TEST_CASE("linear damping opposes the velocity") {
  CHECK(jointDampingTorque(kDefaultJointDamping, 2.0) == doctest::Approx(-0.2));
  CHECK(jointDampingTorque(kDefaultJointDamping, -3.0) == doctest::Approx(0.3));
  const PassiveLimitParameters p{-2.44, 5.05, 1.51, -21.88, -0.6981, 1.81};
  CHECK(passiveJointTorque(p, 0.1, 0.4, 1.5) == doctest::Approx(passiveLimitTorque(p, 0.4) - 0.15));
}

TEST_CASE("passive torque derivatives through CppAD match finite differences (C-infinity)") {
  const PassiveLimitSet set = loadPassiveLimitSet(kLimitsFile);
  for (const auto& [name, p] : set.coordinates) {
    for (double q : {p.theta_lower - 0.05, 0.5 * (p.theta_lower + p.theta_upper), p.theta_upper + 0.05}) {
      CAPTURE(name);
      CAPTURE(q);
      const PassiveLimitParameters row = p;
      checkDerivatives(
          [&](const auto& x) {
            using S = typename std::decay_t<decltype(x)>::value_type;
            return std::vector<S>{passiveJointTorque(row, 0.1, x[0], x[1])};
          },
          {q, 0.7}, DerivativeTolerance{1e-6, 1e-5, 1.0, true});
    }
  }
}

TEST_CASE("limit-file errors name file and key") {
  const std::string ok =
      "[set]\nname = \"x\"\n[knee_angle]\nK1 = -6.09\nK2 = 33.94\nK3 = 11.03\nK4 = -11.33\n"
      "theta_lower = -2.4\ntheta_upper = 0.13\n";
  CHECK(errorOf(ok, "ok").empty());
  std::string msg = errorOf(ok + "K5 = 1\n", "unknown");
  CHECK(msg.find("crutchgait_test_passive_unknown-") != std::string::npos);
  CHECK(msg.find("knee_angle.K5") != std::string::npos);
  std::string flipped = ok;
  flipped.replace(flipped.find("K1 = -6.09"), 10, "K1 = 6.09");
  msg = errorOf(flipped, "sign");
  CHECK(msg.find("knee_angle.K1") != std::string::npos);
  CHECK(msg.find("6.09") != std::string::npos);
  std::string swapped = ok;
  swapped.replace(swapped.find("theta_upper = 0.13"), 18, "theta_upper = -3.0");
  CHECK(errorOf(swapped, "order").find("knee_angle.theta_upper") != std::string::npos);
  CHECK(errorOf("[set]\nname = \"x\"\ndamping = -1\n", "damping").find("set.damping") != std::string::npos);
}
