// Loading MTG parameter sets (models/mtg/*.toml), subject scaling, assembly onto model coordinates and
// patient weakness.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "crutchgait/biomech/mtg.hpp"
#include "toml_reading.hpp"

namespace crutchgait::biomech {

namespace {

std::string numberText(double v) {
  std::ostringstream out;
  out.precision(10);
  out << v;
  return out.str();
}

// Anderson, Madigan & Nussbaum 2007 concentric torque–velocity ratio (docs/sources.md).
double andersonConcentricRatio(double c4, double c5, double omega) {
  return (2.0 * c4 * c5 + omega * (c5 - 3.0 * c4)) / (2.0 * c4 * c5 + omega * (2.0 * c5 - 4.0 * c4));
}

// The rules of Millard et al. 2019 (as in RBDL) replacing Anderson's velocity branches (docs/sources.md).
VelocityCurve andersonVelocityCurve(double c4, double c5, double c6) {
  const double omega_max = std::abs(2.0 * c4 * c5 / (c5 - 3.0 * c4));
  const double tv_half = std::min(andersonConcentricRatio(c4, c5, 0.5 * omega_max), 0.45);
  return makeVelocityCurve(omega_max, tv_half, 1.1 + 0.2 * c6);
}

MtgGenerator readAndersonGenerator(const detail::TableReader& g, const SubjectScaling& subject) {
  g.rejectUnknownKeys(
      {"torque_sign", "c1", "c2", "c3", "c4", "c5", "c6", "b1", "k1", "b2", "k2", "passive_beta"});
  MtgGenerator gen;
  gen.torque_sign = g.sign("torque_sign");
  gen.tau_max = g.positive("c1") * subject.weightTimesHeight();
  gen.active.shape = ActiveAngleShape::Cosine;
  gen.active.width = g.positive("c2");
  gen.active.peak = g.number("c3");
  const double c4 = g.positive("c4"), c5 = g.positive("c5"), c6 = g.number("c6");
  if (c6 < 0.0) g.fail("c6", numberText(c6), "c6 >= 0");
  try {
    gen.velocity = andersonVelocityCurve(c4, c5, c6);
  } catch (const std::invalid_argument& e) {
    g.fail("c5", numberText(c5),
           std::string("coefficients c4, c5, c6 giving a valid velocity curve (") + e.what() + ")");
  }
  // Keep only the exponential terms acting in this generator's direction (b > 0), as RBDL does.
  gen.passive.shape = GeneratorPassiveShape::Exponential;
  gen.passive.beta = g.number("passive_beta", 0.1);
  const std::pair<const char*, const char*> terms[2] = {{"b1", "k1"}, {"b2", "k2"}};
  for (const auto& [bk, kk] : terms) {
    const double b = g.number(bk), k = g.number(kk);
    if (b > 0.0) {
      gen.passive.b[gen.passive.terms] = b;
      gen.passive.k[gen.passive.terms] = k;
      ++gen.passive.terms;
    }
  }
  if (gen.passive.terms == 0) gen.passive.shape = GeneratorPassiveShape::None;
  return gen;
}

struct MillardStrength {
  std::string mode;  // absolute | scaled | normalized
  double factor = 1.0;
};

MtgGenerator readMillardGenerator(const detail::TableReader& g, const MillardStrength& strength) {
  g.rejectUnknownKeys({"torque_sign", "tau_iso", "omega_max", "theta_opt", "sigma", "tv_ecc", "tv_half",
                       "theta_zero", "theta_one", "passive_beta"});
  MtgGenerator gen;
  gen.torque_sign = g.sign("torque_sign");
  gen.tau_max = g.positive("tau_iso") * strength.factor;
  gen.active.shape = ActiveAngleShape::Gaussian;
  gen.active.peak = g.number("theta_opt");
  gen.active.width = g.positive("sigma");
  const double omega_max = g.positive("omega_max");
  const double tv_half = g.number("tv_half"), tv_ecc = g.number("tv_ecc");
  if (!(tv_half > 0.05 && tv_half <= 0.45)) g.fail("tv_half", numberText(tv_half), "0.05 < tv_half <= 0.45");
  if (!(tv_ecc >= 1.05)) g.fail("tv_ecc", numberText(tv_ecc), "tv_ecc >= 1.05");
  try {
    gen.velocity = makeVelocityCurve(omega_max, tv_half, tv_ecc);
  } catch (const std::invalid_argument& e) {
    g.fail("tv_ecc", numberText(tv_ecc), std::string("a valid velocity curve (") + e.what() + ")");
  }
  const bool has_zero = g.has("theta_zero"), has_one = g.has("theta_one");
  if (has_zero != has_one) {
    g.missing(has_zero ? "theta_one" : "theta_zero", "theta_zero and theta_one together (or neither)");
  }
  if (has_zero) {
    gen.passive.shape = GeneratorPassiveShape::Softplus;
    gen.passive.theta_zero = g.number("theta_zero");
    gen.passive.theta_one = g.number("theta_one");
    if (gen.passive.theta_one == gen.passive.theta_zero) {
      g.fail("theta_one", numberText(gen.passive.theta_one), "theta_one != theta_zero");
    }
    gen.passive.torque_at_one = gen.tau_max;
    gen.passive.beta = g.number("passive_beta", 0.1);
  }
  return gen;
}

MillardStrength readMillardStrength(const detail::TableReader& header, const SubjectScaling& subject) {
  MillardStrength s;
  s.mode = header.string("strength");
  if (s.mode == "absolute") {
    s.factor = 1.0;
  } else if (s.mode == "scaled") {
    // Strength ∝ body weight × height, the normalisation of Anderson 2007.
    s.factor = (subject.mass * subject.height) /
               (header.positive("reference_mass") * header.positive("reference_height"));
  } else if (s.mode == "normalized") {
    s.factor = subject.weightTimesHeight();
  } else {
    header.fail("strength", '"' + s.mode + '"', "\"absolute\", \"scaled\" or \"normalized\"");
  }
  return s;
}

}  // namespace

VelocityCurve makeVelocityCurve(double omega_max, double tv_half, double tv_ecc) {
  if (!(omega_max > 0.0 && std::isfinite(omega_max))) {
    throw std::invalid_argument("omega_max = " + numberText(omega_max) + ", expected > 0");
  }
  if (!(tv_half > 0.0 && tv_half < 0.5)) {
    throw std::invalid_argument("tv_half = " + numberText(tv_half) + ", expected in (0, 0.5)");
  }
  VelocityCurve c;
  c.omega_max = omega_max;
  c.tv_half = tv_half;
  c.tv_ecc = tv_ecc;
  c.hill_a = tv_half / (1.0 - 2.0 * tv_half);
  const double slope = (c.hill_a + 1.0) / c.hill_a;  // −f'(0) of the Hill hyperbola in v = ω/ω_max
  const double rise = tv_ecc - 1.0;
  if (!(rise > 0.0 && rise < slope)) {
    throw std::invalid_argument("tv_ecc = " + numberText(tv_ecc) + ", expected in (1, " +
                                numberText(1.0 + slope) + ")");
  }
  // Eccentric branch A − (A−1)c/(c − v): slope −(A−1)/c = −slope at 0 and value tv_ecc at v = −1.
  const double u = rise * slope / (slope - rise);
  c.ecc_asymptote = 1.0 + u;
  c.ecc_c = u / slope;
  c.normaliser = 1.0;
  c.normaliser = 1.0 / velocityFactor(c, 0.0);
  return c;
}

const CoordinateMtgDefinition* MtgSet::find(const std::string& coordinate) const {
  const auto it = coordinates.find(sideFreeCoordinateName(coordinate));
  return it == coordinates.end() ? nullptr : &it->second;
}

MtgSet loadMtgSet(const std::string& path, const SubjectScaling& subject) {
  if (!(subject.mass > 0.0) || !(subject.height > 0.0)) {
    throw std::invalid_argument("loadMtgSet(" + path + "): subject mass " + numberText(subject.mass) +
                                " kg and height " + numberText(subject.height) + " m must be positive");
  }
  const toml::table root = detail::parseTomlFile(path);
  const detail::TableReader file(path, "", root);
  file.rejectUnknownKeys({"set"}, /*allow_tables=*/true);

  MtgSet set;
  set.path = path;
  const detail::TableReader header(path, "set", file.table("set"));
  header.rejectUnknownKeys({"name", "source", "form", "strength", "reference_mass", "reference_height"});
  set.name = header.string("name");
  set.source = header.string("source", "");
  const std::string form = header.string("form");
  if (form != "anderson2007" && form != "millard") {
    header.fail("form", '"' + form + '"', "\"anderson2007\" or \"millard\"");
  }
  MillardStrength strength;
  if (form == "millard") strength = readMillardStrength(header, subject);

  for (const auto& [key, node] : root) {
    const std::string coordinate(key.str());
    if (coordinate == "set") continue;
    const detail::TableReader coord(path, coordinate, *node.as_table());
    coord.rejectUnknownKeys({"angle_offset", "angle_sign", "note"}, /*allow_tables=*/true);
    const double angle_offset = coord.number("angle_offset", 0.0);
    const int angle_sign = coord.sign("angle_sign");

    CoordinateMtgDefinition def;
    def.coordinate = coordinate;
    int generators = 0;
    bool have_positive = false, have_negative = false;
    for (const auto& [gkey, gnode] : coord.raw()) {
      if (!gnode.is_table()) continue;
      const std::string direction(gkey.str());
      const detail::TableReader g(path, coordinate + "." + direction, *gnode.as_table());
      MtgGenerator gen =
          form == "anderson2007" ? readAndersonGenerator(g, subject) : readMillardGenerator(g, strength);
      gen.direction = direction;
      gen.name = coordinate + ":" + direction;
      gen.angle_offset = angle_offset;
      gen.angle_sign = angle_sign;
      ++generators;
      MtgGenerator& slot = gen.torque_sign > 0 ? def.positive : def.negative;
      bool& seen = gen.torque_sign > 0 ? have_positive : have_negative;
      if (seen)
        g.fail("torque_sign", std::to_string(gen.torque_sign),
               "opposite torque signs for the two generators");
      seen = true;
      slot = std::move(gen);
    }
    if (generators != 2 || !have_positive || !have_negative) {
      throw UserError(path, coordinate, std::to_string(generators) + " generator table(s)",
                      "exactly two, one with torque_sign = 1 and one with torque_sign = -1");
    }
    set.coordinates[coordinate] = std::move(def);
  }
  return set;
}

std::vector<MtgPair> assembleMtgPairs(const std::vector<std::string>& coordinates,
                                      const std::vector<const MtgSet*>& sets_by_priority,
                                      const PassiveLimitSet* limits, PassiveSource source) {
  std::vector<MtgPair> pairs;
  pairs.reserve(coordinates.size());
  for (const auto& coordinate : coordinates) {
    const CoordinateMtgDefinition* def = nullptr;
    for (const MtgSet* set : sets_by_priority) {
      if (set && (def = set->find(coordinate))) break;
    }
    if (!def) {
      std::string searched;
      for (const MtgSet* set : sets_by_priority) {
        if (set) searched += (searched.empty() ? "" : ", ") + set->path;
      }
      throw UserError::problem(searched, coordinate,
                               "no MTG parameters for this coordinate (looked for '" +
                                   sideFreeCoordinateName(coordinate) + "' in " +
                                   (searched.empty() ? "no sets" : "these sets") + ")");
    }
    MtgPair pair;
    pair.coordinate = coordinate;
    pair.positive = def->positive;
    pair.negative = def->negative;
    pair.positive.name = coordinate + ":" + def->positive.direction;
    pair.negative.name = coordinate + ":" + def->negative.direction;
    const PassiveLimitParameters* row = limits ? limits->find(coordinate) : nullptr;
    if (limits) pair.damping = limits->damping;
    const bool use_limits = row && source != PassiveSource::Generators;
    if (use_limits) pair.limits = *row;
    pair.generator_passive = source == PassiveSource::Generators || (source == PassiveSource::Auto && !row);
    pairs.push_back(std::move(pair));
  }
  return pairs;
}

void applyWeakness(std::vector<MtgPair>& pairs, const std::map<std::string, double>& factors) {
  for (const auto& [name, factor] : factors) {
    if (!(factor > 0.0) || !std::isfinite(factor)) {
      throw UserError("", "weakness." + name, numberText(factor), "a finite number in (0, inf)");
    }
    MtgGenerator* target = nullptr;
    for (auto& pair : pairs) {
      if (pair.positive.name == name) target = &pair.positive;
      if (pair.negative.name == name) target = &pair.negative;
    }
    if (!target) {
      std::string known;
      for (const auto& pair : pairs)
        known += (known.empty() ? "" : ", ") + pair.positive.name + ", " + pair.negative.name;
      throw UserError("", "weakness", "'" + name + "'", "a known generator: " + known);
    }
    target->strength_scale = factor;
  }
}

std::map<std::string, double> loadWeakness(const std::string& path) {
  const toml::table root = detail::parseTomlFile(path);
  const detail::TableReader file(path, "", root);
  file.rejectUnknownKeys({"tau_max_scale"});
  const detail::TableReader table(path, "tau_max_scale", file.table("tau_max_scale"));
  std::map<std::string, double> factors;
  for (const auto& [key, node] : table.raw()) {
    const std::string name(key.str());
    const double v = table.number(name);
    if (!(v > 0.0)) table.fail(name, detail::describeNode(node), "a factor in (0, inf)");
    factors[name] = v;
  }
  return factors;
}

}  // namespace crutchgait::biomech
