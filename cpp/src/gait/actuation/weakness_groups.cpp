#include "crutchgait/gait/actuation/weakness_groups.hpp"

#include <algorithm>

#include "crutchgait/gait/actuation/mtg.hpp"
#include "crutchgait/gait/problem.hpp"
#include "crutchgait/io/closest_name.hpp"
#include "crutchgait/user_error.hpp"

namespace crutchgait::gait {

namespace {

/// "knee_r" -> {"knee", "_r"}; "back" -> {"back", ""}.
std::pair<std::string, std::string> stemAndSide(const std::string& name) {
  for (const char* side : {"_r", "_l"})
    if (name.size() > 2 && name.compare(name.size() - 2, 2, side) == 0)
      return {name.substr(0, name.size() - 2), side};
  return {name, ""};
}

struct GeneratorName {
  std::string coordinate, direction;
};

GeneratorName splitGenerator(const std::string& generator) {
  const size_t colon = generator.find(':');
  return {generator.substr(0, colon), colon == std::string::npos ? "" : generator.substr(colon + 1)};
}

std::string coordinateGroup(const GeneratorName& g) {
  const auto [stem, side] = stemAndSide(g.coordinate);
  return stem + "_" + g.direction + side;
}

/// A sign is no anatomical direction ("shoulder_positive" says nothing): those keep the coordinate's name.
std::string jointGroup(const multibody::Model& model, const GeneratorName& g) {
  if (g.direction == "positive" || g.direction == "negative") return coordinateGroup(g);
  const int i = model.coordinateIndex(g.coordinate);
  const std::string joint = i >= 0 ? model.joints()[model.coordinates()[i].joint].name : g.coordinate;
  const auto [stem, side] = stemAndSide(joint);
  return stem + "_" + g.direction + side;
}

}  // namespace

std::vector<WeaknessGroup> weaknessGroups(const multibody::Model& model,
                                          const std::vector<biomech::MtgPair>& pairs) {
  std::vector<WeaknessGroup> groups;
  for (const biomech::MtgPair& pair : pairs)
    for (const biomech::MtgGenerator* g : {&pair.positive, &pair.negative})
      groups.push_back({jointGroup(model, splitGenerator(g->name)), g->name});
  // A joint name shared by generators of two coordinates names neither: those take the coordinate's name.
  std::vector<WeaknessGroup> out = groups;
  for (size_t i = 0; i < groups.size(); ++i) {
    const auto shared = std::count_if(groups.begin(), groups.end(),
                                      [&](const WeaknessGroup& g) { return g.name == groups[i].name; });
    if (shared > 1) out[i].name = coordinateGroup(splitGenerator(groups[i].generator));
  }
  return out;
}

std::vector<WeaknessGroup> weaknessGroupsFor(const GaitConfig& config, const std::string& base_dir) {
  const multibody::Model model(modelSpecFor(config, base_dir));
  return weaknessGroups(model, mtgPairsFor(config, model, actuatedCoordinates(model), model.totalMass()));
}

std::map<std::string, double> generatorWeakness(const std::vector<WeaknessGroup>& groups,
                                                const std::map<std::string, double>& weakness) {
  std::map<std::string, double> out;
  std::vector<std::string> known;
  for (const WeaknessGroup& g : groups) known.insert(known.end(), {g.name, g.generator});
  for (const auto& [name, factor] : weakness) {
    const auto match = std::find_if(groups.begin(), groups.end(), [&name = name](const WeaknessGroup& g) {
      return g.name == name || g.generator == name;
    });
    const std::string key = "actuation.weakness." + name;
    if (match == groups.end()) {
      const auto closest = io::closestName(name, known);
      throw UserError("", key, "'" + name + "'",
                      "a muscle group such as '" + groups.front().name + "' or a generator such as '" +
                          groups.front().generator + "' of this model (`crutchgait info` lists them)" +
                          (closest ? "; did you mean '" + *closest + "'?" : ""));
    }
    if (!out.emplace(match->generator, factor).second)
      throw UserError("", key, "'" + name + "'",
                      "each generator once (" + match->generator + " is also given by its other name)");
  }
  return out;
}

}  // namespace crutchgait::gait
