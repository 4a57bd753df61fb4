// Export of a compiled multibody Model to URDF, so the model can be viewed and checked by independent tools
// (Pinocchio, ROS viewers).
//
// Layout: a massless root link "ground" (fixed to the world by the reader); every single-DOF link of the
// compiled model becomes a revolute or prismatic joint named after its coordinate (so coordinate vectors map
// by name), with a massless frame link; every body becomes a link of its own, attached to its frame link by
// a fixed joint "<body>_frame", carrying its inertial element; every named point becomes a massless link
// (a sphere visual when it has a radius) on a fixed joint "<point>_point". Joint limits come from the
// coordinate ranges.
#pragma once

#include <string>

#include "crutchgait/multibody/model.hpp"

namespace crutchgait::io {

/// The model as a URDF document.
std::string modelToUrdf(const multibody::Model& model);

/// Write modelToUrdf(model) to `path`; throws std::runtime_error naming the path when it cannot be written.
void writeUrdf(const multibody::Model& model, const std::string& path);

}  // namespace crutchgait::io
