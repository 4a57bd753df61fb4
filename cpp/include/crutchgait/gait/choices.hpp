// Every choice of a crutch-gait run as a typed value, with its one table of names. The configuration file,
// its validation, its schema and the generated docs read the names from these tables; the gait layer
// switches on the values. Gait patterns and actuation models register their own names (patterns.cpp,
// actuation/actuation.hpp), so that a name is written in one place.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "crutchgait/biomech/anthropometry.hpp"
#include "crutchgait/biomech/human_model.hpp"

namespace crutchgait::gait {

/// The contact schedule and the pattern-specific constraints (one file each in cpp/src/gait/patterns).
enum class Pattern { SwingThrough, ThreePoint, FourPoint, TwoPoint };
/// How the joints are driven (one header each in gait/actuation).
enum class Actuation { TorqueTau, TorqueJerk, Mtg };
enum class Side { Right, Left };
/// bounded: the configured limits of the injured foot and crutches; free: only wide physical bounds.
enum class WeightBearingMode { Bounded, Free };
/// model: ground forces from the contact laws; controls: force variables tied to the laws by constraints.
enum class GrfFormulation { Model, Controls };
enum class Periodicity { Full, Relaxed };
enum class GuessType { Parametric, Solution, Motion };
/// auto: the direct solve, and a continuation when it is no success; off: the direct solve only.
enum class ContinuationMode { Auto, Off };
enum class ContactKind { Foot, Crutch };
enum class ContactRole { Healthy, Injured, Crutch };
using biomech::Dimension;
using biomech::Sex;

/// One entry of a choice table: the value, its name in files, and one line for the docs.
template <class E>
struct Choice {
  E value;
  std::string name;
  std::string doc;
};

/// The table of a choice type, in documentation order (specialized for each type above).
template <class E>
const std::vector<Choice<E>>& choicesOf();

template <class E>
const std::string& nameOf(E value) {
  for (const Choice<E>& c : choicesOf<E>())
    if (c.value == value) return c.name;
  static const std::string invalid = "<invalid>";
  return invalid;
}

template <class E>
std::optional<E> choiceNamed(const std::string& name) {
  for (const Choice<E>& c : choicesOf<E>())
    if (c.name == name) return c.value;
  return std::nullopt;
}

/// True for a value that is in its table (a value cast from a wrong integer is not).
template <class E>
bool isValidChoice(E value) {
  for (const Choice<E>& c : choicesOf<E>())
    if (c.value == value) return true;
  return false;
}

template <class E>
std::vector<std::string> choiceNames() {
  std::vector<std::string> out;
  for (const Choice<E>& c : choicesOf<E>()) out.push_back(c.name);
  return out;
}

/// "_r" or "_l": the suffix of the model's names of that side (hip_flexion_r, foot_l, ...).
const char* suffix(Side side);
Side opposite(Side side);

}  // namespace crutchgait::gait
