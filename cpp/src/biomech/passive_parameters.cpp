// Loading of passive limit-torque sets (models/mtg/passive_limits_*.toml).
#include "crutchgait/biomech/passive_torque.hpp"
#include "toml_reading.hpp"

namespace crutchgait::biomech {

std::string sideFreeCoordinateName(const std::string& coordinate) {
  const auto n = coordinate.size();
  if (n > 2 && coordinate[n - 2] == '_' && (coordinate[n - 1] == 'r' || coordinate[n - 1] == 'l')) {
    return coordinate.substr(0, n - 2);
  }
  return coordinate;
}

const PassiveLimitParameters* PassiveLimitSet::find(const std::string& coordinate) const {
  const auto it = coordinates.find(sideFreeCoordinateName(coordinate));
  return it == coordinates.end() ? nullptr : &it->second;
}

PassiveLimitSet loadPassiveLimitSet(const std::string& path) {
  const toml::table root = detail::parseTomlFile(path);
  detail::TableReader file(path, "", root);
  file.rejectUnknownKeys({"set"}, /*allow_tables=*/true);

  PassiveLimitSet set;
  set.path = path;
  const detail::TableReader header(path, "set", file.table("set"));
  header.rejectUnknownKeys({"name", "source", "damping"});
  set.name = header.string("name");
  set.source = header.string("source", "");
  set.damping = header.number("damping", kDefaultJointDamping);
  if (set.damping < 0.0)
    header.fail("damping", std::to_string(set.damping), "a non-negative damping [N·m·s/rad]");

  for (const auto& [key, node] : root) {
    const std::string coordinate(key.str());
    if (coordinate == "set") continue;
    const detail::TableReader row(path, coordinate, *node.as_table());
    row.rejectUnknownKeys({"K1", "K2", "K3", "K4", "theta_lower", "theta_upper"});
    PassiveLimitParameters p;
    p.k1 = row.number("K1");
    p.k2 = row.number("K2");
    p.k3 = row.number("K3");
    p.k4 = row.number("K4");
    p.theta_lower = row.number("theta_lower");
    p.theta_upper = row.number("theta_upper");
    // The K1 term must push back (negative torque) past the upper limit and the K3 term forward past the
    // lower one; anything else would be a sign error in the file.
    if (p.k1 > 0.0) row.fail("K1", std::to_string(p.k1), "K1 <= 0 (torque past the upper limit is negative)");
    if (p.k2 < 0.0) row.fail("K2", std::to_string(p.k2), "K2 >= 0 (grows past the upper limit)");
    if (p.k3 < 0.0) row.fail("K3", std::to_string(p.k3), "K3 >= 0 (torque past the lower limit is positive)");
    if (p.k4 > 0.0) row.fail("K4", std::to_string(p.k4), "K4 <= 0 (grows past the lower limit)");
    if (!(p.theta_lower < p.theta_upper)) {
      row.fail("theta_upper", std::to_string(p.theta_upper), "theta_upper > theta_lower");
    }
    set.coordinates[coordinate] = p;
  }
  return set;
}

}  // namespace crutchgait::biomech
