// Muscle torque generators (MTGs): per actuated coordinate an agonist/antagonist pair,
//   τ = a₊·τmax₊·f_A₊(θ₊)·f_V₊(ω₊) − a₋·τmax₋·f_A₋(θ₋)·f_V₋(ω₋) + τ_passive(θ, ω),
// with θ_g = s_θ·(θ − θ_offset) the generator's own angle convention and ω_g = s_τ·ω its concentric
// velocity (positive when the joint moves the way the generator pulls). Curve shapes: Anderson et al. 2007
// (cosine torque–angle) or Millard et al. 2019 Gymnast (Gaussian torque–angle), both with Millard's
// torque–velocity rules, as C-infinity surrogates (see docs/actuation.md). Evaluation is templated on the
// scalar and branch-free in it (branches only on constant parameters), so it tapes with CppAD.
#pragma once

#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "crutchgait/biomech/parameter_file.hpp"
#include "crutchgait/biomech/passive_torque.hpp"
#include "crutchgait/biomech/smooth.hpp"

namespace crutchgait::biomech {

// ---- smoothing constants (documented in docs/actuation.md) ----
/// Cosine lobe floor: f_A = positivePart(cos, ε); f_A ≥ 0, error ≤ ε/2 = 0.005 at the lobe edge.
inline constexpr double kCosineLobeSmoothing = 0.01;
/// Concentric/eccentric blend width in normalised velocity ω/ω_max (i.e. 1 % of ω_max).
inline constexpr double kVelocityBranchSmoothing = 0.01;
/// Floor of f_V past ω_max (torque never reverses): error ≤ 0.005 at ω = ω_max.
inline constexpr double kVelocityFloorSmoothing = 0.01;
/// Gymnast passive surrogate: fraction of the asymptotic slope reached at θ_one.
inline constexpr double kPassiveSlopeFractionAtOne = 0.99;
/// Millard's default normalised passive stiffness at one isometric torque: k·(θ_one − θ_zero) = 4.6.
inline constexpr double kPassiveNormalisedStiffness = 4.6;

// ---- curve parameters (all angles in the generator's own convention, radians) ----

enum class ActiveAngleShape { Cosine, Gaussian };

/// Cosine (Anderson): f_A = max(0, cos(width·(θ_g − peak))), width = c2 [1/rad], peak = c3.
/// Gaussian (Gymnast): f_A = exp(−(θ_g − peak)²/(2·width²)), width = σ [rad], peak = θ_opt.
struct ActiveAngleCurve {
  ActiveAngleShape shape = ActiveAngleShape::Gaussian;
  double peak = 0.0;
  double width = 1.0;
};

/// Millard torque–velocity: Hill hyperbola on the concentric side (f(0) = 1, f(ω_max/2) = tv_half,
/// f(ω_max) = 0), a rational eccentric branch with the same slope at 0 reaching tv_ecc at ω = −ω_max.
/// Build with makeVelocityCurve (it derives the shape constants).
struct VelocityCurve {
  double omega_max = 10.0;  ///< rad/s
  double tv_half = 0.2;
  double tv_ecc = 1.2;
  // derived by makeVelocityCurve:
  double hill_a = 0.0;         ///< f_con(v) = a(1 − v)/(a + v), v = ω/ω_max
  double ecc_asymptote = 0.0;  ///< f_ecc(v) = A − (A − 1)·c/(c − v), v ≤ 0
  double ecc_c = 0.0;
  double normaliser = 1.0;  ///< makes the smoothed f(0) exactly 1
};

/// Validates (ω_max > 0, 0 < tv_half < 0.5, 1 < tv_ecc < 1 + concentric slope) and derives the constants;
/// throws std::invalid_argument naming the bad value.
VelocityCurve makeVelocityCurve(double omega_max, double tv_half, double tv_ecc);

enum class GeneratorPassiveShape { None, Exponential, Softplus };

/// The generator's own passive torque (≥ 0, acting in the generator's direction), times Millard's damping
/// factor (1 − β·ω_g/ω_max).
/// Exponential (Anderson Eq. 1, positive branches only, as RBDL): Σ b_i·exp(k_i·θ_g), b_i in N·m.
/// Softplus (C∞ surrogate of the Gymnast curve): ≈ 0 before θ_zero, torque_at_one at θ_one, slope
/// 4.6·torque_at_one/(θ_one − θ_zero) there, linear beyond.
struct GeneratorPassiveCurve {
  GeneratorPassiveShape shape = GeneratorPassiveShape::None;
  int terms = 0;
  std::array<double, 2> b{0.0, 0.0};
  std::array<double, 2> k{0.0, 0.0};
  double theta_zero = 0.0;
  double theta_one = 0.0;
  double torque_at_one = 0.0;  ///< N·m (the set's τ_iso, not reduced by weakness)
  double beta = 0.1;           ///< Millard's passive damping fraction (RBDL mBetaMax)
};

/// One single-direction generator, resolved for a subject and mapped onto one model coordinate.
struct MtgGenerator {
  std::string name;             ///< "<coordinate>:<direction>", e.g. "knee_angle_l:extension"
  std::string direction;        ///< "flexion", "extension", "plantarflexion", …
  double tau_max = 0.0;         ///< subject-scaled maximal isometric torque [N·m]
  double strength_scale = 1.0;  ///< patient weakness factor applied to tau_max (active part only)
  int torque_sign = 1;          ///< s_τ: sign of this generator's torque in the model coordinate
  double angle_offset = 0.0;    ///< θ_offset [rad], model coordinate
  int angle_sign = 1;           ///< s_θ
  ActiveAngleCurve active;
  VelocityCurve velocity;
  GeneratorPassiveCurve passive;
};

// ---- curve evaluation ----

template <class S>
S activeAngleFactor(const ActiveAngleCurve& c, const S& theta_g) {
  using std::cos;
  using std::exp;
  const S d = theta_g - c.peak;
  if (c.shape == ActiveAngleShape::Cosine)
    return smooth::positivePart(cos(c.width * d), kCosineLobeSmoothing);
  return exp(-(d * d) / (2.0 * c.width * c.width));
}

/// f_V(ω_g), ω_g > 0 concentric. C∞: the concentric branch sees the smooth positive part of v, the
/// eccentric branch the smooth negative part, so neither is evaluated beyond its pole.
template <class S>
S velocityFactor(const VelocityCurve& c, const S& omega_g) {
  const S v = omega_g / c.omega_max;
  const S v_pos = smooth::positivePart(v, kVelocityBranchSmoothing);
  const S v_neg = v - v_pos;
  const S concentric = c.hill_a * (1.0 - v_pos) / (c.hill_a + v_pos);
  const S eccentric = c.ecc_asymptote - (c.ecc_asymptote - 1.0) * c.ecc_c / (c.ecc_c - v_neg);
  return c.normaliser * smooth::positivePart(concentric + eccentric - 1.0, kVelocityFloorSmoothing);
}

/// Passive torque of one generator in its own direction (≥ 0 up to the damping factor).
template <class S>
S generatorPassiveTorque(const GeneratorPassiveCurve& p, double omega_max, const S& theta_g,
                         const S& omega_g) {
  using std::exp;
  using std::log;
  if (p.shape == GeneratorPassiveShape::None) return S(0.0);
  S elastic(0.0);
  if (p.shape == GeneratorPassiveShape::Exponential) {
    for (int i = 0; i < p.terms; ++i) elastic += p.b[i] * exp(p.k[i] * theta_g);
  } else {
    // softplus s/B·ln(1 + e^{B(x − x0)}) with x = 0 at θ_zero, 1 at θ_one; constants fixed by p(1) = 1,
    // p'(1) = 4.6 with 99 % of the asymptotic slope reached at x = 1.
    const double z1 = std::log(kPassiveSlopeFractionAtOne / (1.0 - kPassiveSlopeFractionAtOne));
    const double slope = kPassiveNormalisedStiffness / kPassiveSlopeFractionAtOne;
    const double sharpness = slope * std::log1p(std::exp(z1));
    const double x0 = 1.0 - z1 / sharpness;
    const S x = (theta_g - p.theta_zero) / (p.theta_one - p.theta_zero);
    elastic = p.torque_at_one * (slope / sharpness) * log(1.0 + exp(sharpness * (x - x0)));
  }
  return elastic * (1.0 - p.beta * omega_g / omega_max);
}

/// Contribution of one generator to the coordinate torque, split into active and passive parts (both
/// already carrying s_τ, i.e. in the model coordinate).
template <class S>
struct GeneratorTorque {
  S active;   ///< s_τ·a·τmax·scale·f_A·f_V
  S passive;  ///< s_τ·(generator passive), zero if not used
};

template <class S>
GeneratorTorque<S> generatorTorque(const MtgGenerator& g, const S& activation, const S& theta, const S& omega,
                                   bool include_passive) {
  const S theta_g = double(g.angle_sign) * (theta - g.angle_offset);
  const S omega_g = double(g.torque_sign) * omega;
  const double strength = g.tau_max * g.strength_scale;
  GeneratorTorque<S> out;
  out.active = double(g.torque_sign) * strength * activation * activeAngleFactor(g.active, theta_g) *
               velocityFactor(g.velocity, omega_g);
  out.passive =
      include_passive
          ? double(g.torque_sign) * generatorPassiveTorque(g.passive, g.velocity.omega_max, theta_g, omega_g)
          : S(0.0);
  return out;
}

// ---- coordinate-level pair ----

/// Where a coordinate's passive torque comes from (besides the linear damping, always applied).
enum class PassiveSource {
  Auto,        ///< limit torques where the limit set has the coordinate, else the generators' own curves
  Limits,      ///< limit torques only (none if the set lacks the coordinate)
  Generators,  ///< the generators' own passive curves only
};

struct MtgPair {
  std::string coordinate;  ///< model coordinate, e.g. "knee_angle_r"
  MtgGenerator positive;   ///< torque_sign = +1
  MtgGenerator negative;   ///< torque_sign = −1
  bool generator_passive = false;
  std::optional<PassiveLimitParameters> limits;
  double damping = kDefaultJointDamping;  ///< N·m·s/rad
};

template <class S>
struct MtgTorque {
  S active_positive;  ///< ≥ 0
  S active_negative;  ///< ≤ 0
  S passive;          ///< generator passive + limit torque + damping
  S total;
};

template <class S>
MtgTorque<S> mtgTorque(const MtgPair& pair, const S& a_positive, const S& a_negative, const S& theta,
                       const S& omega) {
  const GeneratorTorque<S> pos =
      generatorTorque(pair.positive, a_positive, theta, omega, pair.generator_passive);
  const GeneratorTorque<S> neg =
      generatorTorque(pair.negative, a_negative, theta, omega, pair.generator_passive);
  MtgTorque<S> out;
  out.active_positive = pos.active;
  out.active_negative = neg.active;
  out.passive = pos.passive + neg.passive + jointDampingTorque(pair.damping, omega);
  if (pair.limits) out.passive += passiveLimitTorque(*pair.limits, theta);
  out.total = out.active_positive + out.active_negative + out.passive;
  return out;
}

// ---- activation dynamics ----

/// ȧ = (u − a)/τ(u, a), τ = τ_deact + (τ_act − τ_deact)·H(u − a), H a tanh step of half-width
/// switch_width (activation units). Defaults: 50 ms / 50 ms, as in RBDL's torque-muscle example model
/// (docs/sources.md).
struct ActivationDynamics {
  double activation_time = 0.05;    ///< s
  double deactivation_time = 0.05;  ///< s
  double switch_width = 0.01;
};

template <class S>
S activationRate(const ActivationDynamics& d, const S& excitation, const S& activation) {
  const S diff = excitation - activation;
  const S tau =
      d.deactivation_time + (d.activation_time - d.deactivation_time) * smooth::step(diff, d.switch_width);
  return diff / tau;
}

// ---- parameter sets ----

/// Subject data for strength scaling. Anderson's normalisation uses g = 9.81 (RBDL keeps it fixed).
struct SubjectScaling {
  double mass = 75.0;    ///< kg
  double height = 1.75;  ///< m
  double weightTimesHeight() const { return mass * 9.81 * height; }
};

/// The two generators of one side-free coordinate of a set ("knee_angle"), already subject-scaled; names
/// carry the side-free coordinate until assembled onto a model coordinate.
struct CoordinateMtgDefinition {
  std::string coordinate;
  MtgGenerator positive;
  MtgGenerator negative;
};

struct MtgSet {
  std::string name;
  std::string source;
  std::string path;
  std::map<std::string, CoordinateMtgDefinition> coordinates;
  const CoordinateMtgDefinition* find(const std::string& coordinate) const;  ///< side suffix ignored
};

/// Loads an MTG set file (models/mtg/*.toml; forms "anderson2007" and "millard") and scales it to the
/// subject. Throws crutchgait::UserError naming file, key, value and expectation.
MtgSet loadMtgSet(const std::string& path, const SubjectScaling& subject);

/// Builds one pair per model coordinate, taking each from the first set (in priority order) that has it.
/// Throws crutchgait::UserError listing the sets searched when a coordinate is in none of them.
std::vector<MtgPair> assembleMtgPairs(const std::vector<std::string>& coordinates,
                                      const std::vector<const MtgSet*>& sets_by_priority,
                                      const PassiveLimitSet* limits,
                                      PassiveSource source = PassiveSource::Auto);

/// Patient weakness: multiplies tau_max of named generators ("knee_angle_l:extension") by factors in
/// (0, ∞). Throws crutchgait::UserError for unknown names (listing the known ones) or bad factors.
void applyWeakness(std::vector<MtgPair>& pairs, const std::map<std::string, double>& factors);

/// Reads a `[tau_max_scale]` table of generator name → factor from a TOML file.
std::map<std::string, double> loadWeakness(const std::string& path);

}  // namespace crutchgait::biomech
