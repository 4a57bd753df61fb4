// Human-readable model files (TOML, format in docs/model_format.md): read into a validated ModelSpec,
// write a ModelSpec back out. Errors (crutchgait::UserError) name the file, the entry and the problem.
#pragma once

#include <string>

#include "crutchgait/multibody/model.hpp"
#include "crutchgait/user_error.hpp"

namespace crutchgait::io {

/// Read and validate a model file (validation = multibody::Model's, with the file name added). A malformed or
/// inconsistent file is a UserError: file = the file, key = the entry ("joint 'knee_r'"), then the problem.
multibody::ModelSpec readModelFile(const std::string& path);
/// Parse model-file text; `source_name` stands for the file in error messages.
multibody::ModelSpec parseModelToml(const std::string& text, const std::string& source_name);

/// The model as a commented TOML document; numbers are written so that reading them back is exact.
std::string modelToToml(const multibody::ModelSpec& spec);
void writeModelFile(const multibody::ModelSpec& spec, const std::string& path);

}  // namespace crutchgait::io
