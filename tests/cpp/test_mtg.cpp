// Muscle torque generators: parameter sets against the literature numbers (Anderson et al. 2007 Table 3,
// Millard et al. 2019's Gymnast set; docs/sources.md), curve properties, sign mappings onto OpenSim
// coordinates, weakness, activation dynamics, file errors, and first/second derivatives through a CppAD
// tape against finite differences.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "crutchgait/biomech/mtg.hpp"
#include "crutchgait/testing/scratch_path.hpp"
#include "derivative_check.hpp"

using namespace crutchgait::biomech;
using crutchgait::testing::checkDerivatives;
using crutchgait::testing::DerivativeTolerance;

namespace {

const std::string kModels = CRUTCHGAIT_MODELS_DIR;
std::string mtgFile(const std::string& name) {
  return kModels + "/mtg/" + name + ".toml";
}

const SubjectScaling kAndersonReference{75.0, 1.75};  // the subject of the derived table below
const SubjectScaling kGymnast{69.6, 1.732};

const MtgGenerator& generator(const MtgSet& set, const std::string& coordinate,
                              const std::string& direction) {
  const CoordinateMtgDefinition* def = set.find(coordinate);
  REQUIRE(def != nullptr);
  if (def->positive.direction == direction) return def->positive;
  REQUIRE(def->negative.direction == direction);
  return def->negative;
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const auto path = crutchgait::testing::scratchPath("crutchgait_test_mtg_" + name + ".toml");
  std::ofstream(path) << text;
  return path.string();
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Derived from Anderson et al. 2007 Table 3 by hand (not by the code under test): τ_iso = c1·m·g·h for
// 75 kg / 1.75 m, angle of peak c3 [deg, Anderson convention], ω_max = |2c4c5/(c5 − 3c4)|, the tv_half
// RBDL uses and tv_ecc = 1.1 + 0.2·c6.
struct AndersonDerived {
  const char* file;
  const char* coordinate;
  const char* direction;
  double tau_iso, peak_deg, omega_max, tv_half, tv_ecc;
};
const AndersonDerived kAndersonDerived[] = {
    {"anderson2007_young_male", "hip_flexion", "extension", 207.3, 53.4, 6.52, 0.450, 1.148},
    {"anderson2007_young_female", "hip_flexion", "extension", 233.0, 71.2, 6.45, 0.450, 1.133},
    {"anderson2007_middle_aged_male", "hip_flexion", "extension", 220.2, 67.4, 6.61, 0.450, 1.164},
    {"anderson2007_middle_aged_female", "hip_flexion", "extension", 180.3, 71.1, 5.97, 0.450, 1.163},
    {"anderson2007_senior_male", "hip_flexion", "extension", 185.4, 64.5, 6.43, 0.450, 1.195},
    {"anderson2007_senior_female", "hip_flexion", "extension", 177.7, 88.4, 6.64, 0.450, 1.172},
    {"anderson2007_young_male", "hip_flexion", "flexion", 145.5, -12.3, 8.86, 0.450, 1.144},
    {"anderson2007_young_female", "hip_flexion", "flexion", 163.5, -20.1, 9.02, 0.450, 1.131},
    {"anderson2007_middle_aged_male", "hip_flexion", "flexion", 137.8, -11.0, 8.58, 0.450, 1.141},
    {"anderson2007_middle_aged_female", "hip_flexion", "flexion", 117.2, -11.2, 9.05, 0.450, 1.137},
    {"anderson2007_senior_male", "hip_flexion", "flexion", 130.0, -15.4, 7.93, 0.450, 1.159},
    {"anderson2007_senior_female", "hip_flexion", "flexion", 104.3, -24.2, 8.82, 0.450, 1.139},
    {"anderson2007_young_male", "knee_angle", "extension", 209.9, 64.9, 20.02, 0.197, 1.119},
    {"anderson2007_young_female", "knee_angle", "extension", 204.7, 73.0, 18.15, 0.200, 1.135},
    {"anderson2007_middle_aged_male", "knee_angle", "extension", 200.9, 67.2, 20.01, 0.198, 1.153},
    {"anderson2007_middle_aged_female", "knee_angle", "extension", 164.8, 65.4, 17.54, 0.198, 1.147},
    {"anderson2007_senior_male", "knee_angle", "extension", 176.4, 61.1, 26.54, 0.119, 1.177},
    {"anderson2007_senior_female", "knee_angle", "extension", 159.7, 65.3, 17.75, 0.161, 1.193},
    {"anderson2007_young_male", "knee_angle", "flexion", 112.0, 29.9, 26.57, 0.197, 1.161},
    {"anderson2007_young_female", "knee_angle", "flexion", 103.0, 36.4, 21.97, 0.201, 1.135},
    {"anderson2007_middle_aged_male", "knee_angle", "flexion", 104.3, 30.0, 24.52, 0.195, 1.146},
    {"anderson2007_middle_aged_female", "knee_angle", "flexion", 77.3, 23.0, 22.32, 0.198, 1.170},
    {"anderson2007_senior_male", "knee_angle", "flexion", 88.8, 25.0, 22.68, 0.197, 1.183},
    {"anderson2007_senior_female", "knee_angle", "flexion", 77.3, 25.5, 14.86, 0.197, 1.178},
    {"anderson2007_young_male", "ankle_angle", "plantarflexion", 122.3, 23.4, 11.76, 0.411, 1.159},
    {"anderson2007_young_female", "ankle_angle", "plantarflexion", 133.9, 24.3, 10.25, 0.411, 1.138},
    {"anderson2007_middle_aged_male", "ankle_angle", "plantarflexion", 146.8, 31.6, 7.23, 0.405, 1.170},
    {"anderson2007_middle_aged_female", "ankle_angle", "plantarflexion", 119.7, 21.8, 9.85, 0.420, 1.170},
    {"anderson2007_senior_male", "ankle_angle", "plantarflexion", 136.5, 28.5, 5.83, 0.411, 1.214},
    {"anderson2007_senior_female", "ankle_angle", "plantarflexion", 160.9, 33.2, 36.82, 0.124, 1.170},
    {"anderson2007_young_male", "ankle_angle", "dorsiflexion", 42.5, -10.7, 17.27, 0.112, 1.266},
    {"anderson2007_young_female", "ankle_angle", "dorsiflexion", 34.8, -17.3, 21.48, 0.112, 1.254},
    {"anderson2007_middle_aged_male", "ankle_angle", "dorsiflexion", 36.1, -16.3, 15.60, 0.113, 1.300},
    {"anderson2007_middle_aged_female", "ankle_angle", "dorsiflexion", 30.9, -14.6, 14.71, 0.112, 1.301},
    {"anderson2007_senior_male", "ankle_angle", "dorsiflexion", 37.3, -10.0, 13.98, 0.111, 1.340},
    {"anderson2007_senior_female", "ankle_angle", "dorsiflexion", 28.3, -21.1, 8.62, 0.144, 1.380},
};

// Model coordinate angle at which a generator's own angle equals θ_g.
double coordinateAngle(const MtgGenerator& g, double theta_g) {
  return g.angle_offset + theta_g / g.angle_sign;
}

double isometricActive(const MtgGenerator& g, double theta) {
  return generatorTorque<double>(g, 1.0, theta, 0.0, false).active;
}

}  // namespace

TEST_CASE("Anderson 2007 sets reproduce the quantities derived from Table 3") {
  for (const auto& row : kAndersonDerived) {
    const std::string label = std::string(row.file) + " " + row.coordinate + " " + row.direction;
    CAPTURE(label);
    const MtgSet set = loadMtgSet(mtgFile(row.file), kAndersonReference);
    const MtgGenerator& g = generator(set, row.coordinate, row.direction);
    CHECK(std::abs(g.tau_max - row.tau_iso) <= 0.051);                      // table rounded to 0.1 N·m
    CHECK(std::abs(g.active.peak * 180.0 / M_PI - row.peak_deg) <= 0.051);  // table rounded to 0.1°
    CHECK(g.velocity.omega_max == doctest::Approx(row.omega_max).epsilon(1.5e-3));
    CHECK(g.velocity.tv_half == doctest::Approx(row.tv_half).epsilon(5e-3));
    CHECK(g.velocity.tv_ecc == doctest::Approx(row.tv_ecc).epsilon(1e-3));
    // The isometric torque at full activation peaks at c3 with the value τ_iso.
    const double theta_peak = coordinateAngle(g, g.active.peak);
    const double peak = isometricActive(g, theta_peak);
    CHECK(std::abs(peak) == doctest::Approx(g.tau_max).epsilon(1e-4));
    CHECK(std::abs(isometricActive(g, theta_peak + 0.05)) < std::abs(peak));
    CHECK(std::abs(isometricActive(g, theta_peak - 0.05)) < std::abs(peak));
    // Half the lobe width away from the peak the cosine is cos(π/4).
    const double quarter = M_PI / (4.0 * g.active.width);
    CHECK(std::abs(isometricActive(g, coordinateAngle(g, g.active.peak + quarter))) ==
          doctest::Approx(g.tau_max * std::cos(M_PI / 4)).epsilon(1e-4));
  }
}

TEST_CASE("Anderson cosine lobes never reach their periodic neighbour inside the joint ranges") {
  // f_A = max(0, cos) is periodic: a second lobe would start 3π/(2·c2) from the peak. Check that no joint
  // angle within the passive-limit range (widened by 0.2 rad) gets there, for every Anderson row.
  const PassiveLimitSet limits = loadPassiveLimitSet(mtgFile("passive_limits_predsim"));
  for (const char* file :
       {"anderson2007_young_male", "anderson2007_young_female", "anderson2007_middle_aged_male",
        "anderson2007_middle_aged_female", "anderson2007_senior_male", "anderson2007_senior_female"}) {
    const MtgSet set = loadMtgSet(mtgFile(file), kAndersonReference);
    for (const auto& [name, def] : set.coordinates) {
      const PassiveLimitParameters* range = limits.find(name);
      REQUIRE(range != nullptr);
      for (const MtgGenerator* g : {&def.positive, &def.negative}) {
        for (double q : {range->theta_lower - 0.2, range->theta_upper + 0.2}) {
          const double theta_g = g->angle_sign * (q - g->angle_offset);
          CHECK(g->active.width * std::abs(theta_g - g->active.peak) < 1.5 * M_PI);
        }
      }
    }
  }
}

TEST_CASE("torque signs map onto OpenSim coordinates (knee_angle flexion negative, ankle + dorsiflexion)") {
  const MtgSet anderson = loadMtgSet(mtgFile("anderson2007_young_male"), kAndersonReference);
  const MtgSet gymnast = loadMtgSet(mtgFile("gymnast_whole_body"), kGymnast);
  struct Expect {
    const MtgSet* set;
    const char* coordinate;
    const char* positive_direction;  // the generator that increases the OpenSim coordinate
    double theta_where_active;       // a model angle inside both active lobes
  };
  const Expect expected[] = {
      {&anderson, "hip_flexion", "flexion", 0.3},        {&anderson, "knee_angle", "extension", -0.8},
      {&anderson, "ankle_angle", "dorsiflexion", 0.0},   {&gymnast, "hip_flexion", "flexion", 0.3},
      {&gymnast, "knee_angle", "extension", -0.8},       {&gymnast, "ankle_angle", "dorsiflexion", 0.0},
      {&gymnast, "lumbar_extension", "extension", -0.2}, {&gymnast, "arm_flex", "flexion", 0.5},
      {&gymnast, "elbow_flex", "flexion", 0.8},          {&gymnast, "wrist_flex", "flexion", 0.3},
      {&gymnast, "wrist_dev", "ulnar_deviation", 0.0},
  };
  for (const auto& e : expected) {
    CAPTURE(e.coordinate);
    const CoordinateMtgDefinition* def = e.set->find(std::string(e.coordinate) + "_r");
    REQUIRE(def != nullptr);
    CHECK(def->positive.direction == e.positive_direction);
    CHECK(def->positive.torque_sign == 1);
    CHECK(def->negative.torque_sign == -1);
    CHECK(isometricActive(def->positive, e.theta_where_active) > 1.0);
    CHECK(isometricActive(def->negative, e.theta_where_active) < -1.0);
  }
  // Anatomical check of the knee mapping: knee extensors peak with the knee flexed 64.9°, i.e. at
  // knee_angle = −1.133 rad, and are weak near full extension.
  const MtgGenerator& knee_ext = generator(anderson, "knee_angle", "extension");
  CHECK(isometricActive(knee_ext, -1.133) == doctest::Approx(209.9).epsilon(1e-3));
  CHECK(isometricActive(knee_ext, -1.133) > 3.0 * isometricActive(knee_ext, 0.0));
  // Plantarflexors pull the ankle toward plantarflexion (negative ankle_angle) and peak dorsiflexed.
  const MtgGenerator& pf = generator(anderson, "ankle_angle", "plantarflexion");
  CHECK(isometricActive(pf, 0.408) == doctest::Approx(-122.3).epsilon(1e-3));
}

TEST_CASE("torque-velocity curve: Millard rules, smooth across zero velocity") {
  const double tv_halves[] = {0.112, 0.197, 0.411, 0.45};
  const double tv_eccs[] = {1.266, 1.119, 1.159, 1.148};
  for (int i = 0; i < 4; ++i) {
    CAPTURE(tv_halves[i]);
    const VelocityCurve c = makeVelocityCurve(10.0, tv_halves[i], tv_eccs[i]);
    CHECK(velocityFactor(c, 0.0) == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(velocityFactor(c, 5.0) == doctest::Approx(tv_halves[i]).epsilon(5e-3));
    CHECK(velocityFactor(c, -10.0) == doctest::Approx(tv_eccs[i]).epsilon(3e-3));
    CHECK(velocityFactor(c, 10.0) < 6e-3);
    CHECK(velocityFactor(c, 10.0) > 0.0);
    CHECK(velocityFactor(c, 30.0) > 0.0);  // never reverses past ω_max
    CHECK(velocityFactor(c, -1e3) < c.ecc_asymptote * c.normaliser + 1e-9);
    // Strictly decreasing on a fine grid through the concentric/eccentric blend and up to ω_max.
    double previous = velocityFactor(c, -30.0);
    for (double w = -29.9; w <= 9.9; w += 0.01) {
      const double f = velocityFactor(c, w);
      CHECK(f < previous);
      previous = f;
    }
  }
  CHECK_THROWS_AS(makeVelocityCurve(-1.0, 0.2, 1.2), std::invalid_argument);
  CHECK_THROWS_AS(makeVelocityCurve(10.0, 0.5, 1.2), std::invalid_argument);
  CHECK_THROWS_AS(makeVelocityCurve(10.0, 0.2, 1.0), std::invalid_argument);
}

TEST_CASE("concentric motion weakens and eccentric motion strengthens each generator") {
  const MtgSet set = loadMtgSet(mtgFile("anderson2007_young_female"), SubjectScaling{60.0, 1.60});
  const auto pairs = assembleMtgPairs({"hip_flexion_r", "knee_angle_l", "ankle_angle_r"}, {&set}, nullptr);
  const double angles[] = {0.3, -0.9, 0.1};
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const MtgPair& p = pairs[i];
    CAPTURE(p.coordinate);
    const double q = angles[i];
    const double iso_pos = mtgTorque<double>(p, 1.0, 0.0, q, 0.0).active_positive;
    // + generator: moving in + direction is concentric.
    CHECK(mtgTorque<double>(p, 1.0, 0.0, q, 2.0).active_positive < iso_pos);
    CHECK(mtgTorque<double>(p, 1.0, 0.0, q, -2.0).active_positive > iso_pos);
    const double iso_neg = mtgTorque<double>(p, 0.0, 1.0, q, 0.0).active_negative;
    CHECK(mtgTorque<double>(p, 0.0, 1.0, q, -2.0).active_negative > iso_neg);  // concentric: less negative
    CHECK(mtgTorque<double>(p, 0.0, 1.0, q, 2.0).active_negative < iso_neg);
    // Activation scales linearly.
    CHECK(mtgTorque<double>(p, 0.4, 0.0, q, 0.0).active_positive == doctest::Approx(0.4 * iso_pos));
  }
}

TEST_CASE("Gymnast set: published τ_iso at θ_opt, passive curve through θ_zero/θ_one, strength scaling") {
  const MtgSet gymnast = loadMtgSet(mtgFile("gymnast_whole_body"), kGymnast);  // scale factor 1
  struct Row {
    const char* coordinate;
    const char* direction;
    double tau_iso, theta_opt, theta_zero, theta_one;
  };
  const Row rows[] = {
      {"lumbar_extension", "extension", 687.864, 1.5506, 0.306223, 1.35342},
      {"arm_flex", "flexion", 91.1388, 0.890118, -0.523599, -1.0472},
      {"elbow_flex", "extension", 69.8728, 1.64319, 2.0944, 2.61799},
      {"knee_angle", "flexion", 98.7579, 1.02974, 0.0, -0.174533},
  };
  for (const auto& r : rows) {
    CAPTURE(r.coordinate);
    const MtgGenerator& g = generator(gymnast, r.coordinate, r.direction);
    CHECK(g.tau_max == doctest::Approx(r.tau_iso));
    CHECK(std::abs(isometricActive(g, coordinateAngle(g, r.theta_opt))) ==
          doctest::Approx(r.tau_iso).epsilon(1e-9));
    const auto passive = [&](double theta_g) {
      return generatorTorque<double>(g, 0.0, coordinateAngle(g, theta_g), 0.0, true).passive;
    };
    CHECK(std::abs(passive(r.theta_one)) == doctest::Approx(r.tau_iso).epsilon(1e-9));
    CHECK(std::abs(passive(r.theta_zero)) < 1e-6 * r.tau_iso);
    CHECK(passive(r.theta_one) * g.torque_sign > 0.0);  // acts in the generator's direction
    // Slope 4.6·τ_iso/(θ_one − θ_zero) at θ_one (Millard's default stiffness).
    const double h = 1e-6, dtheta = r.theta_one - r.theta_zero;
    const double slope = (passive(r.theta_one + h) - passive(r.theta_one - h)) / (2 * h);
    CHECK(std::abs(slope) == doctest::Approx(4.6 * r.tau_iso / std::abs(dtheta)).epsilon(1e-6));
  }
  // The Gymnast ankle rows are Anderson's young-male curves with τ_iso ×1.136 (RBDL GymnastWholeBody).
  const MtgSet anderson = loadMtgSet(mtgFile("anderson2007_young_male"), kGymnast);
  const MtgGenerator& pf_g = generator(gymnast, "ankle_angle", "plantarflexion");
  const MtgGenerator& pf_a = generator(anderson, "ankle_angle", "plantarflexion");
  CHECK(pf_a.tau_max == doctest::Approx(112.3).epsilon(1e-3));
  CHECK(pf_g.tau_max / pf_a.tau_max == doctest::Approx(1.136).epsilon(1e-3));
  CHECK(pf_g.velocity.omega_max == doctest::Approx(pf_a.velocity.omega_max).epsilon(1e-4));
  CHECK(pf_g.velocity.tv_half == doctest::Approx(pf_a.velocity.tv_half).epsilon(1e-3));
  // "scaled" strength follows body weight × height.
  const MtgSet smaller = loadMtgSet(mtgFile("gymnast_whole_body"), SubjectScaling{60.0, 1.60});
  CHECK(generator(smaller, "elbow_flex", "flexion").tau_max ==
        doctest::Approx(101.384 * 60.0 * 1.60 / (69.6 * 1.732)));
}

TEST_CASE("generic set: normalised strengths scale with the subject; passive only where no limit row") {
  const MtgSet generic = loadMtgSet(mtgFile("generic"), kAndersonReference);
  CHECK(generator(generic, "hip_adduction", "abduction").tau_max == doctest::Approx(0.09 * 75 * 9.81 * 1.75));
  CHECK(generator(generic, "arm_rot", "positive").tau_max == doctest::Approx(0.043 * 75 * 9.81 * 1.75));
  const PassiveLimitSet limits = loadPassiveLimitSet(mtgFile("passive_limits_predsim"));
  const auto pairs = assembleMtgPairs({"hip_adduction_r", "arm_add_l", "pro_sup_r", "mtp_angle_l"},
                                      {&generic}, &limits, PassiveSource::Auto);
  CHECK(pairs[0].limits.has_value());
  CHECK_FALSE(pairs[0].generator_passive);
  CHECK_FALSE(pairs[1].limits.has_value());
  CHECK(pairs[1].generator_passive);
  // arm_add: strongly abducted (−2 rad) the adductor-side passive pushes back (+); adducted (0.45) the other.
  CHECK(mtgTorque<double>(pairs[1], 0.0, 0.0, -2.0, 0.0).passive > 10.0);
  CHECK(mtgTorque<double>(pairs[1], 0.0, 0.0, 0.45, 0.0).passive < -10.0);
  CHECK(std::abs(mtgTorque<double>(pairs[1], 0.0, 0.0, -0.3, 0.0).passive) < 1e-3);
  // Every coordinate the 3D model actuates is covered by Anderson + Gymnast + generic.
  const MtgSet anderson = loadMtgSet(mtgFile("anderson2007_young_male"), kAndersonReference);
  const MtgSet gymnast = loadMtgSet(mtgFile("gymnast_whole_body"), kAndersonReference);
  const std::vector<std::string> all = {
      "hip_flexion_r",    "hip_adduction_r", "hip_rotation_r",   "knee_angle_r",   "ankle_angle_r",
      "subtalar_angle_r", "mtp_angle_r",     "lumbar_extension", "lumbar_bending", "lumbar_rotation",
      "arm_flex_r",       "arm_add_r",       "arm_rot_r",        "elbow_flex_r",   "pro_sup_r",
      "wrist_flex_r",     "wrist_dev_r"};
  const auto assembled = assembleMtgPairs(all, {&anderson, &gymnast, &generic}, &limits);
  CHECK(assembled.size() == all.size());
  CHECK(assembled[0].positive.tau_max == doctest::Approx(145.5).epsilon(6e-4));  // Anderson has priority
  CHECK(assembled[0].positive.name == "hip_flexion_r:flexion");
}

TEST_CASE("passive source options and linear damping") {
  const MtgSet gymnast = loadMtgSet(mtgFile("gymnast_whole_body"), kGymnast);
  const PassiveLimitSet limits = loadPassiveLimitSet(mtgFile("passive_limits_predsim"));
  const auto with_limits = assembleMtgPairs({"knee_angle_r"}, {&gymnast}, &limits, PassiveSource::Limits)[0];
  const auto with_curves =
      assembleMtgPairs({"knee_angle_r"}, {&gymnast}, &limits, PassiveSource::Generators)[0];
  CHECK(with_limits.limits.has_value());
  CHECK_FALSE(with_limits.generator_passive);
  CHECK_FALSE(with_curves.limits.has_value());
  CHECK(with_curves.generator_passive);
  // Hyperextended knee (+0.2 rad): both passive models push toward flexion (negative).
  CHECK(mtgTorque<double>(with_limits, 0.0, 0.0, 0.2, 0.0).passive < -5.0);
  CHECK(mtgTorque<double>(with_curves, 0.0, 0.0, 0.2, 0.0).passive < -5.0);
  // Damping 0.1 N·m·s/rad opposes the velocity.
  const double d = mtgTorque<double>(with_limits, 0.0, 0.0, -1.0, 3.0).passive -
                   mtgTorque<double>(with_limits, 0.0, 0.0, -1.0, 0.0).passive;
  CHECK(d == doctest::Approx(-0.3));
  CHECK(assembleMtgPairs({"elbow_flex_r"}, {&gymnast}, nullptr)[0].damping == doctest::Approx(0.1));
}

TEST_CASE("patient weakness scales the active torque of named generators only") {
  const MtgSet set = loadMtgSet(mtgFile("anderson2007_young_male"), kAndersonReference);
  auto pairs = assembleMtgPairs({"knee_angle_r", "knee_angle_l"}, {&set}, nullptr, PassiveSource::Generators);
  const double q = -1.0, w = 0.5;
  const auto before_l = mtgTorque<double>(pairs[1], 1.0, 1.0, q, w);
  const auto before_r = mtgTorque<double>(pairs[0], 1.0, 1.0, q, w);
  applyWeakness(pairs, {{"knee_angle_l:extension", 0.4}});
  const auto after_l = mtgTorque<double>(pairs[1], 1.0, 1.0, q, w);
  const auto after_r = mtgTorque<double>(pairs[0], 1.0, 1.0, q, w);
  CHECK(after_l.active_positive == doctest::Approx(0.4 * before_l.active_positive));
  CHECK(after_l.active_negative == doctest::Approx(before_l.active_negative));
  CHECK(after_l.passive == doctest::Approx(before_l.passive));
  CHECK(after_r.total == doctest::Approx(before_r.total));

  const std::string unknown = errorOf([&] { applyWeakness(pairs, {{"knee_angle_x:extension", 0.5}}); });
  CHECK(contains(unknown, "knee_angle_x:extension"));
  CHECK(contains(unknown, "knee_angle_l:flexion"));  // lists the known names
  for (double bad : {0.0, -0.5, double(INFINITY), double(NAN)}) {
    CAPTURE(bad);
    const std::string msg = errorOf([&] { applyWeakness(pairs, {{"knee_angle_r:flexion", bad}}); });
    CHECK(contains(msg, "knee_angle_r:flexion"));
    CHECK(contains(msg, "(0, inf)"));
  }
  const std::string file = writeTemp("weakness", "[tau_max_scale]\n\"knee_angle_l:extension\" = 0.3\n");
  CHECK(loadWeakness(file).at("knee_angle_l:extension") == doctest::Approx(0.3));
  const std::string bad_file =
      writeTemp("weakness_bad", "[tau_max_scale]\n\"knee_angle_l:extension\" = -2\n");
  const std::string msg = errorOf([&] { loadWeakness(bad_file); });
  CHECK(contains(msg, bad_file));
  CHECK(contains(msg, "tau_max_scale.knee_angle_l:extension"));
}

TEST_CASE("activation dynamics: first order with separate activation/deactivation time constants") {
  const ActivationDynamics d{0.015, 0.060, 0.01};
  CHECK(activationRate(d, 1.0, 0.2) == doctest::Approx(0.8 / 0.015).epsilon(1e-6));
  CHECK(activationRate(d, 0.0, 0.7) == doctest::Approx(-0.7 / 0.060).epsilon(1e-6));
  CHECK(activationRate(d, 0.5, 0.5) == 0.0);
  const ActivationDynamics rbdl;  // 50 ms / 50 ms
  CHECK(activationRate(rbdl, 0.3, 0.1) == doctest::Approx(0.2 / 0.05));
  checkDerivatives(
      [&](const auto& x) {
        using S = typename std::decay_t<decltype(x)>::value_type;
        return std::vector<S>{activationRate(d, x[0], x[1])};
      },
      {0.505, 0.5}, DerivativeTolerance{1e-6, 1e-5, 1.0, true});
}

TEST_CASE("MTG torque derivatives through a CppAD tape match finite differences") {
  const MtgSet anderson = loadMtgSet(mtgFile("anderson2007_young_male"), kAndersonReference);
  const MtgSet gymnast = loadMtgSet(mtgFile("gymnast_whole_body"), kAndersonReference);
  const MtgSet generic = loadMtgSet(mtgFile("generic"), kAndersonReference);
  const PassiveLimitSet limits = loadPassiveLimitSet(mtgFile("passive_limits_predsim"));
  const auto pairs =
      assembleMtgPairs({"knee_angle_r", "ankle_angle_l", "elbow_flex_r", "arm_add_r", "hip_flexion_l"},
                       {&anderson, &gymnast, &generic}, &limits);
  // Per coordinate: angles across its physiological range (mid, both ends, and where the passive terms
  // engage), crossed with velocities that are concentric, zero (branch blend), near ω_max and eccentric.
  const std::vector<std::vector<double>> angles = {{-0.8, -0.1, -1.9, 0.05},
                                                   {0.1, -0.3, 0.4, -0.6},
                                                   {0.8, 0.1, 2.2, 1.5},
                                                   {-0.3, -1.7, 0.25, 0.0},
                                                   {0.3, -0.4, 1.2, 0.0}};
  const double velocities[] = {1.5, 0.0, 8.0, -6.0};
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const MtgPair& pair = pairs[i];
    for (double q : angles[i]) {
      for (double w : velocities) {
        CAPTURE(pair.coordinate);
        CAPTURE(q);
        CAPTURE(w);
        checkDerivatives(
            [&](const auto& x) {
              using S = typename std::decay_t<decltype(x)>::value_type;
              const MtgTorque<S> t = mtgTorque<S>(pair, x[0], x[1], x[2], x[3]);
              return std::vector<S>{t.total, t.active_positive, t.active_negative, t.passive};
            },
            {0.3, 0.7, q, w}, DerivativeTolerance{1e-6, 2e-5, 1.0, true});
      }
    }
  }
  // The Anderson cosine lobe edge and the velocity blend around ω = 0 are C²: second derivatives agree
  // with finite differences right at the switch.
  const MtgGenerator& knee_flex = generator(anderson, "knee_angle", "flexion");
  const double edge = coordinateAngle(knee_flex, knee_flex.active.peak + M_PI / (2 * knee_flex.active.width));
  checkDerivatives(
      [&](const auto& x) {
        using S = typename std::decay_t<decltype(x)>::value_type;
        return std::vector<S>{generatorTorque<S>(knee_flex, S(1.0), x[0], x[1], true).active};
      },
      {edge, 0.0}, DerivativeTolerance{1e-6, 2e-5, 1.0, true});
}

TEST_CASE("parameter-file errors name the file, the key, the value and the expectation") {
  const std::string base =
      "[set]\nname = \"t\"\nform = \"millard\"\nstrength = \"absolute\"\n"
      "[elbow_flex]\nangle_sign = 1\n"
      "[elbow_flex.flexion]\ntorque_sign = 1\ntau_iso = 100.0\nomega_max = 18.0\ntheta_opt = 0.3\n"
      "sigma = 3.6\ntv_ecc = 1.37\ntv_half = 0.19\n"
      "[elbow_flex.extension]\ntorque_sign = -1\ntau_iso = 70.0\nomega_max = 18.0\ntheta_opt = 1.6\n"
      "sigma = 1.3\ntv_ecc = 1.3\ntv_half = 0.19\n";
  const SubjectScaling s{70.0, 1.7};
  CHECK(loadMtgSet(writeTemp("ok", base), s).coordinates.size() == 1);

  auto expectError = [&](const std::string& name, const std::string& text, std::vector<std::string> parts) {
    CAPTURE(name);
    const std::string path = writeTemp(name, text);
    const std::string msg = errorOf([&] { loadMtgSet(path, s); });
    CAPTURE(msg);
    CHECK(contains(msg, path));
    for (const auto& p : parts) CHECK(contains(msg, p));
  };
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string t = base;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  expectError("unknown_key", replace("sigma = 3.6", "sigma = 3.6\nsigmaa = 2"),
              {"elbow_flex.flexion.sigmaa", "no such key"});
  expectError("bad_value", replace("tau_iso = 100.0", "tau_iso = -100.0"),
              {"elbow_flex.flexion.tau_iso", "-100", "positive"});
  expectError("bad_type", replace("tau_iso = 100.0", "tau_iso = \"strong\""),
              {"elbow_flex.flexion.tau_iso", "\"strong\"", "a number"});
  expectError("bad_sign", replace("angle_sign = 1", "angle_sign = 2"),
              {"elbow_flex.angle_sign", "2", "+1 or -1"});
  expectError("missing", replace("theta_opt = 0.3\n", ""), {"elbow_flex.flexion.theta_opt", "missing"});
  expectError("tv_half", replace("tv_half = 0.19", "tv_half = 0.6"), {"elbow_flex.flexion.tv_half", "0.6"});
  expectError("form", replace("form = \"millard\"", "form = \"hill\""),
              {"set.form", "\"hill\"", "anderson2007"});
  expectError("strength", replace("strength = \"absolute\"", "strength = \"huge\""),
              {"set.strength", "\"huge\""});
  expectError("same_sign", replace("torque_sign = -1", "torque_sign = 1"), {"torque_sign", "opposite"});
  expectError("syntax", base + "[[[broken", {"TOML syntax error", "line"});
  expectError("unknown_top", replace("[set]", "[sett]\nx = 1\n[set]"), {"sett"});
  CHECK(contains(errorOf([&] { loadMtgSet("/nonexistent/file.toml", s); }), "/nonexistent/file.toml"));

  const MtgSet ok = loadMtgSet(writeTemp("ok", base), s);
  const std::string msg = errorOf([&] { assembleMtgPairs({"knee_angle_r"}, {&ok}, nullptr); });
  CHECK(contains(msg, "knee_angle_r"));
  CHECK(contains(msg, "crutchgait_test_mtg_ok-"));
}
