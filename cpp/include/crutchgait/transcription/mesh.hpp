// A mesh of one phase: intervals on the normalized phase time s in [0, 1], each with its LGR degree.
#pragma once

#include <string>
#include <vector>

namespace crutchgait::transcription {

struct Mesh {
  std::vector<double> breaks;  ///< K + 1 strictly increasing values from 0 to 1
  std::vector<int> degrees;    ///< K collocation-point counts

  static Mesh uniform(int intervals, int degree);
  /// Intervals with the given breaks (0 and 1 included) and one degree for all.
  static Mesh fromBreaks(std::vector<double> breaks, int degree);
  int intervals() const { return static_cast<int>(degrees.size()); }
  int collocationPoints() const;
  /// Throws std::invalid_argument naming the offending entry.
  void validate(const std::string& owner = "mesh") const;
};

}  // namespace crutchgait::transcription

namespace crutchgait::transcription {
/// Normalized times s of the state nodes of a mesh: every collocation point, then s = 1.
std::vector<double> meshNodeFractions(const Mesh& mesh);
}  // namespace crutchgait::transcription
