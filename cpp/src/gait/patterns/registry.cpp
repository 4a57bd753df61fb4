// The registry of gait patterns: one line each (the pattern's file defines it).
#include <stdexcept>

#include "crutchgait/gait/pattern.hpp"

namespace crutchgait::gait {

const GaitPattern& swingThroughPattern();
const GaitPattern& threePointPattern();
const GaitPattern& fourPointPattern();
const GaitPattern& twoPointPattern();

const std::vector<const GaitPattern*>& registeredPatterns() {
  static const std::vector<const GaitPattern*> patterns = {
      &swingThroughPattern(),
      &threePointPattern(),
      &fourPointPattern(),
      &twoPointPattern(),
  };
  return patterns;
}

const GaitPattern& patternOf(Pattern id) {
  for (const GaitPattern* p : registeredPatterns())
    if (p->id() == id) return *p;
  throw std::logic_error("patternOf: pattern value " + std::to_string(static_cast<int>(id)) +
                         " is not registered");
}

}  // namespace crutchgait::gait
