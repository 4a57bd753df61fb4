// The model files shipped in models/: every reference subject in every dimension, as the builder makes
// them today. A test checks the shipped files against this list so they never drift.
#pragma once

#include <string>
#include <vector>

#include "crutchgait/multibody/model.hpp"

namespace crutchgait::io {

struct ReferenceModel {
  std::string file_name;  ///< e.g. "female_160cm_60kg_2d.toml"
  multibody::ModelSpec spec;
};

std::vector<ReferenceModel> referenceModels();

/// Write every reference model file into `directory` (the generator of models/).
void writeReferenceModels(const std::string& directory);

}  // namespace crutchgait::io
