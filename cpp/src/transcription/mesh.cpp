#include "crutchgait/transcription/mesh.hpp"

#include <numeric>
#include <stdexcept>

namespace crutchgait::transcription {

Mesh Mesh::uniform(int intervals, int degree) {
  if (intervals < 1)
    throw std::invalid_argument("mesh: " + std::to_string(intervals) + " intervals (expected >= 1)");
  Mesh mesh;
  for (int k = 0; k <= intervals; ++k) mesh.breaks.push_back(static_cast<double>(k) / intervals);
  mesh.breaks.back() = 1.0;
  mesh.degrees.assign(intervals, degree);
  mesh.validate();
  return mesh;
}

Mesh Mesh::fromBreaks(std::vector<double> breaks, int degree) {
  Mesh mesh;
  mesh.breaks = std::move(breaks);
  mesh.degrees.assign(mesh.breaks.size() > 1 ? mesh.breaks.size() - 1 : 0, degree);
  mesh.validate();
  return mesh;
}

int Mesh::collocationPoints() const {
  return std::accumulate(degrees.begin(), degrees.end(), 0);
}

void Mesh::validate(const std::string& owner) const {
  if (degrees.empty()) throw std::invalid_argument(owner + ": no intervals (expected >= 1)");
  if (breaks.size() != degrees.size() + 1)
    throw std::invalid_argument(owner + ": " + std::to_string(breaks.size()) + " breaks for " +
                                std::to_string(degrees.size()) + " intervals (expected intervals + 1)");
  if (breaks.front() != 0.0 || breaks.back() != 1.0)
    throw std::invalid_argument(owner + ": breaks must start at 0 and end at 1 (got " +
                                std::to_string(breaks.front()) + " .. " + std::to_string(breaks.back()) +
                                ")");
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k)
    if (!(breaks[k + 1] > breaks[k]))
      throw std::invalid_argument(owner + ": breaks[" + std::to_string(k + 1) +
                                  "] = " + std::to_string(breaks[k + 1]) + " is not greater than breaks[" +
                                  std::to_string(k) + "]");
  for (std::size_t k = 0; k < degrees.size(); ++k)
    if (degrees[k] < 1 || degrees[k] > 60)
      throw std::invalid_argument(owner + ": degrees[" + std::to_string(k) +
                                  "] = " + std::to_string(degrees[k]) + " (expected 1..60)");
}

}  // namespace crutchgait::transcription

#include "crutchgait/transcription/lgr.hpp"

namespace crutchgait::transcription {
std::vector<double> meshNodeFractions(const Mesh& mesh) {
  mesh.validate();
  std::vector<double> s;
  for (int k = 0; k < mesh.intervals(); ++k) {
    const LgrPoints lgr = lgrPoints(mesh.degrees[k]);
    const double h = 0.5 * (mesh.breaks[k + 1] - mesh.breaks[k]);
    for (int i = 0; i < lgr.degree; ++i) s.push_back(mesh.breaks[k] + (lgr.points[i] + 1.0) * h);
  }
  s.push_back(1.0);
  return s;
}
}  // namespace crutchgait::transcription
