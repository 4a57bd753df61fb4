#include "crutchgait/run/run_summary.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "crutchgait/user_error.hpp"
#include "crutchgait/user_file.hpp"

namespace crutchgait::run {

namespace {

using Json = nlohmann::ordered_json;

/// The number `key` of `object` in printf `format`; null (how NaN and infinities are written) or a missing
/// key reads "nan".
std::string num(const Json& object, const char* key, const char* format) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_number()) return "nan";
  const Json& value = *it;
  char text[64];
  std::snprintf(text, sizeof text, format, value.get<double>());
  return text;
}

void stagesLines(std::ostream& out, const Json& stages) {
  if (!stages.is_array() || stages.size() <= 1) return;
  out << "solves of this run:\n";
  for (const Json& s : stages) {
    out << "  " << s.value("name", "") << " (speed " << num(s, "speed", "%g") << " m/s, stride "
        << num(s, "stride", "%g") << " m, injured foot " << num(s, "injured_foot_min", "%g") << "-"
        << num(s, "injured_foot_max", "%g") << " BW): " << s.value("iterations", 0) << " of "
        << s.value("iteration_limit", 0) << " iterations, " << num(s, "solve_time_s", "%.1f") << " s, "
        << s.value("status", "");
    const std::string warm_start = s.value("warm_start", "");
    out << (warm_start.empty() ? "" : "; " + warm_start) << "\n";
  }
}

void objectiveLine(std::ostream& out, const Json& d) {
  out << "objective " << num(d, "objective", "%.6g") << " =";
  const char* separator = " ";
  const Json terms = d.value("objective_terms", Json::object());
  for (const auto& term : terms.items()) {
    out << separator << term.key() << " " << num(terms, term.key().c_str(), "%.4g");
    separator = ", ";
  }
  out << "\n";
}

void peaksLine(std::ostream& out, const Json& peaks) {
  if (!peaks.is_object() || peaks.empty()) return;
  out << "peak vertical force [body weights]:";
  const char* separator = " ";
  for (const auto& peak : peaks.items()) {
    out << separator << peak.key() << " " << num(peak.value(), "vertical_bw", "%.2f");
    separator = ", ";
  }
  out << "\n";
}

/// Each contact's mean load in its stance and its share of the vertical impulse.
void weightBearingLine(std::ostream& out, const Json& bearing) {
  if (!bearing.is_object() || bearing.empty()) return;
  out << "weight bearing [mean in stance (BW), share of vertical impulse]:";
  const char* separator = " ";
  for (const auto& b : bearing.items()) {
    char share[32];
    std::snprintf(share, sizeof share, "%.0f %%", 100.0 * b.value().value("impulse_share", 0.0));
    out << separator << b.key() << " " << num(b.value(), "mean_stance_bw", "%.2f") << ", " << share;
    separator = "; ";
  }
  out << "\n";
}

void checksLines(std::ostream& out, const Json& checks) {
  if (!checks.is_array() || checks.empty()) return;
  std::vector<Json> failed;
  for (const Json& c : checks)
    if (!c.value("passed", false)) failed.push_back(c);
  if (failed.empty()) {
    out << "all " << checks.size() << " physics checks passed\n";
    return;
  }
  out << failed.size() << " of " << checks.size() << " physics checks failed:\n";
  for (const Json& c : failed)
    out << "  " << c.value("name", "") << " = " << num(c, "value", "%.3g") << " " << c.value("unit", "")
        << " > " << num(c, "limit", "%.3g") << " (" << c.value("meaning", "") << ")\n";
}

/// The mesh refinement's passes and the largest mesh error, where it is.
void meshLines(std::ostream& out, const Json& d) {
  const Json mesh = d.value("mesh", Json());
  if (mesh.is_object()) {
    const Json passes = mesh.value("refinement", Json::object()).value("passes", Json::array());
    if (passes.size() > 1) {
      out << "mesh refinement (" << mesh["refinement"].value("stop_reason", "") << "):";
      const char* separator = " ";
      for (const Json& p : passes) {
        out << separator << p.value("intervals", 0) << " intervals " << p.value("iterations", 0)
            << " it. error " << num(p, "max_error", "%.2g");
        separator = "; ";
      }
      out << "\n";
    }
  }
  const Json error = d.value("mesh_error", Json());
  if (!error.is_object()) return;
  const int worst = error.value("worst_interval", 0);
  const Json intervals = error.value("intervals", Json::array());
  const double duration = d.value("duration_s", 0.0);
  out << "mesh error: largest " << num(error, "max_relative_error", "%.2g") << " (relative) in interval "
      << worst;
  if (worst < static_cast<int>(intervals.size()) && duration > 0.0) {
    const Json& k = intervals[worst];
    char where[64];
    std::snprintf(where, sizeof where, ", %.1f-%.1f %% of the cycle",
                  100.0 * k.value("t_start_s", 0.0) / duration, 100.0 * k.value("t_end_s", 0.0) / duration);
    out << where;
  }
  out << ", " << error.value("worst_state", "") << " off by " << num(error, "worst_absolute_error", "%.3g")
      << " (rad, m, or per s)\n";
}

/// The loads crutch users' clinical problems come from: grip, wrist, elbow, shoulder and lumbar ("back").
bool upperBodyJoint(const std::string& joint) {
  for (const char* prefix : {"crutch_grip", "wrist", "elbow", "shoulder", "back"})
    if (joint.rfind(prefix, 0) == 0) return true;
  return false;
}

void jointLoadsLine(std::ostream& out, const Json& loads) {
  const Json peaks = loads.is_object() ? loads.value("peaks", Json::object()) : Json::object();
  const char* separator = " ";
  for (const auto& peak : peaks.items()) {
    if (!upperBodyJoint(peak.key())) continue;
    if (*separator == ' ') out << "peak joint loads [body weights; body weight x height]:";
    out << separator << peak.key() << " " << num(peak.value(), "force_bw", "%.2f") << "; "
        << num(peak.value(), "moment_bw_height", "%.3f");  // nan: a model file's run, its height unknown
    separator = ", ";
  }
  if (*separator == ',') out << "\n";
}

}  // namespace

std::string runSummary(const Json& d, const std::string& folder) {
  std::ostringstream out;
  stagesLines(out, d.value("stages", Json::array()));
  out << "status: " << d.value("status", "") << " after " << d.value("iterations", 0) << " iterations, "
      << num(d, "solve_time_s", "%.1f") << " s (NLP evaluation " << num(d, "nlp_evaluation_time_s", "%.1f")
      << " s)\n";
  objectiveLine(out, d);
  peaksLine(out, d.value("peaks", Json::object()));
  jointLoadsLine(out, d.value("joint_loads", Json::object()));
  weightBearingLine(out, d.value("weight_bearing", Json::object()));
  checksLines(out, d.value("physics_checks", Json::array()));
  meshLines(out, d);
  for (const Json& w : d.value("warnings", Json::array())) out << "warning: " << w.get<std::string>() << "\n";
  const Json not_written = d.value("not_written", Json::array());
  if (!not_written.empty()) {
    out << "not written:";
    const char* separator = " ";
    for (const Json& name : not_written) {
      out << separator << name.get<std::string>();
      separator = ", ";
    }
    out << "\n";
  }
  out << "result: " << folder << "\n";
  return out.str();
}

std::string runSummary(const std::string& folder) {
  const std::string path = (std::filesystem::path(folder) / "result.json").string();
  const std::string text = readUserFile(path, "result.json", kTableFileLimit);
  Json document;
  try {
    document = Json::parse(text);
  } catch (const Json::exception& e) {
    throw UserError::problem(path, "", std::string("not JSON: ") + e.what());
  }
  return runSummary(document, folder);
}

}  // namespace crutchgait::run
