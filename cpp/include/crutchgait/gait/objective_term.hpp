// A term of the gait objective: its name, weight, integrand over the node context, and whether it is
// divided by the distance travelled (a cost of transport). A term of weight zero is not taped.
#pragma once

#include <functional>
#include <string>

#include "crutchgait/gait/node_context.hpp"

namespace crutchgait::gait {

struct ObjectiveTerm {
  std::string name;
  double weight = 0.0;
  bool per_distance = true;  ///< weight / stride: the term is a cost per metre walked
  std::function<AD(const NodeContext&)> integrand;
};

}  // namespace crutchgait::gait
