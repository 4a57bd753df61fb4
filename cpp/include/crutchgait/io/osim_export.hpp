// Export of a multibody Model to an OpenSim 4.x model file (.osim), so the model opens in OpenSim tools.
//
// Each user joint becomes a CustomJoint (a WeldJoint when it has no coordinate) with PhysicalOffsetFrames
// for its parent and child frames; its steps are mapped onto OpenSim's SpatialTransform, which applies up to
// three rotations (each about an axis of the frame reached by the previous one) followed by up to three
// translations along axes of the joint's parent frame. A step sequence fits when every coordinate-driven
// rotation comes after every translation that is driven or sits between driven steps. A locked rotation
// between driven steps moves behind the last driven rotation (the later axes turned to match: exact) and
// into the child offset frame, because Simbody leaves Constant rotation angles out of its velocity
// Jacobian; locked translations between driven steps become Constant functions; locked steps before the
// first or after the last driven step are folded into the offset frames. Coordinates carry their ranges and
// defaults; named points become Markers. Actuators given to the export become CoordinateActuators in the
// ForceSet (torque = control x optimal force), so that Moco or CMC can drive the model.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "crutchgait/multibody/model.hpp"

namespace crutchgait::io {

/// Raised when a joint's step sequence has no OpenSim SpatialTransform equivalent; names the joint.
class ExportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A torque (or force) source on one coordinate: an OpenSim CoordinateActuator named `<coordinate>_actuator`.
struct OsimActuator {
  std::string coordinate;
  double optimal_force = 0.0;  ///< N m (rotation) or N (translation) at control 1
};

/// The OpenSim name of the actuator of `coordinate` (its path is /forceset/<name>).
std::string osimActuatorName(const std::string& coordinate);

/// The OpenSim path of a coordinate's state `variable` ("value" or "speed"):
/// /jointset/<joint>/<coordinate>/<variable>. Throws std::invalid_argument for an unknown coordinate.
std::string osimStatePath(const multibody::Model& model, const std::string& coordinate,
                          const std::string& variable);

/// The model as an OpenSim 4.x .osim document, with a CoordinateActuator per entry of `actuators`.
/// Throws std::invalid_argument for an actuator on a coordinate the model lacks or a non-positive force.
std::string modelToOsim(const multibody::Model& model, const std::vector<OsimActuator>& actuators = {});

/// Write modelToOsim(model) to `path`; throws std::runtime_error naming the path when it cannot be written.
void writeOsim(const multibody::Model& model, const std::string& path);

}  // namespace crutchgait::io
