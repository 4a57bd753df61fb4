// Human-readable model files (TOML, format in docs/model_format.md): read into a validated ModelSpec,
// write a ModelSpec back out. Errors name the file, the entry and the problem.
#pragma once

#include <stdexcept>
#include <string>

#include "crutchgait/multibody/model.hpp"

namespace crutchgait::io {

/// A malformed or inconsistent model file; the message reads "<file>: <entry>: <problem>".
class ModelFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Read and validate a model file (validation = multibody::Model's, with the file name added).
multibody::ModelSpec readModelFile(const std::string& path);
/// Parse model-file text; `source_name` stands for the file in error messages.
multibody::ModelSpec parseModelToml(const std::string& text, const std::string& source_name);

/// The model as a commented TOML document; numbers are written so that reading them back is exact.
std::string modelToToml(const multibody::ModelSpec& spec);
void writeModelFile(const multibody::ModelSpec& spec, const std::string& path);

}  // namespace crutchgait::io
