#include "crutchgait/gait/choices.hpp"

#include "crutchgait/gait/actuation/actuation.hpp"
#include "crutchgait/gait/pattern.hpp"

namespace crutchgait::gait {

template <>
const std::vector<Choice<Pattern>>& choicesOf<Pattern>() {
  static const std::vector<Choice<Pattern>> table = [] {
    std::vector<Choice<Pattern>> out;
    for (const GaitPattern* p : registeredPatterns()) out.push_back({p->id(), p->name(), p->description()});
    return out;
  }();
  return table;
}

template <>
const std::vector<Choice<Actuation>>& choicesOf<Actuation>() {
  static const std::vector<Choice<Actuation>> table = actuationChoices();
  return table;
}

template <>
const std::vector<Choice<Side>>& choicesOf<Side>() {
  static const std::vector<Choice<Side>> table = {{Side::Right, "right", "the right leg"},
                                                  {Side::Left, "left", "the left leg"}};
  return table;
}

template <>
const std::vector<Choice<WeightBearingMode>>& choicesOf<WeightBearingMode>() {
  static const std::vector<Choice<WeightBearingMode>> table = {
      {WeightBearingMode::Bounded, "bounded",
       "the injured foot and the crutches within the configured limits"},
      {WeightBearingMode::Free, "free",
       "wide physical bounds (3 BW) and the protection term: the injured foot's load is predicted from the "
       "patient's strength and tolerated load"}};
  return table;
}

template <>
const std::vector<Choice<GrfFormulation>>& choicesOf<GrfFormulation>() {
  static const std::vector<Choice<GrfFormulation>> table = {
      {GrfFormulation::Model, "model", "ground forces from the contact laws as functions of the states"},
      {GrfFormulation::Controls, "controls",
       "ground forces as variables, tied to the contact laws by equality constraints"}};
  return table;
}

template <>
const std::vector<Choice<Periodicity>>& choicesOf<Periodicity>() {
  static const std::vector<Choice<Periodicity>> table = {
      {Periodicity::Full, "full", "every state but the forward translation returns to its start"},
      {Periodicity::Relaxed, "relaxed",
       "joint angles end within gait.relaxed_tolerance_deg of their start; every foot and crutch tip still "
       "advances exactly one stride"}};
  return table;
}

template <>
const std::vector<Choice<GuessType>>& choicesOf<GuessType>() {
  static const std::vector<Choice<GuessType>> table = {
      {GuessType::Parametric, "parametric", "the built-in crutch-gait guess of the pattern"},
      {GuessType::Solution, "solution",
       "a previous result folder, on any mesh, duration and stride; on the same mesh it restarts from the "
       "previous NLP iterate with its multipliers"},
      {GuessType::Motion, "motion", "a .mot/.sto/.csv motion with columns named after coordinates"}};
  return table;
}

template <>
const std::vector<Choice<ContinuationMode>>& choicesOf<ContinuationMode>() {
  static const std::vector<Choice<ContinuationMode>> table = {
      {ContinuationMode::Auto, "auto",
       "the direct solve; when it is no success within solver.direct_iterations, the easier neighbour (the "
       "reference speed, stride and weight-bearing limits) and steps toward the target, each warm-started "
       "from the last with primal and dual values"},
      {ContinuationMode::Off, "off", "the direct solve only"}};
  return table;
}

template <>
const std::vector<Choice<ContactKind>>& choicesOf<ContactKind>() {
  static const std::vector<Choice<ContactKind>> table = {
      {ContactKind::Foot, "foot", "contact spheres of a foot"},
      {ContactKind::Crutch, "crutch", "a crutch tip"}};
  return table;
}

template <>
const std::vector<Choice<ContactRole>>& choicesOf<ContactRole>() {
  static const std::vector<Choice<ContactRole>> table = {
      {ContactRole::Healthy, "healthy", "the healthy foot"},
      {ContactRole::Injured, "injured", "the injured foot"},
      {ContactRole::Crutch, "crutch", "a crutch"}};
  return table;
}

template <>
const std::vector<Choice<Dimension>>& choicesOf<Dimension>() {
  static const std::vector<Choice<Dimension>> table = {
      {Dimension::D2, biomech::dimensionName(Dimension::D2), "sagittal-plane model"},
      {Dimension::D2_5, biomech::dimensionName(Dimension::D2_5),
       "sagittal legs and trunk, arms that also abduct (crutches beside the body)"},
      {Dimension::D3, biomech::dimensionName(Dimension::D3), "full 3D model"}};
  return table;
}

template <>
const std::vector<Choice<Sex>>& choicesOf<Sex>() {
  static const std::vector<Choice<Sex>> table = {
      {Sex::Female, "female", "de Leva's female segment parameters"},
      {Sex::Male, "male", "de Leva's male segment parameters"}};
  return table;
}

const char* suffix(Side side) {
  return side == Side::Right ? "_r" : "_l";
}

Side opposite(Side side) {
  return side == Side::Right ? Side::Left : Side::Right;
}

}  // namespace crutchgait::gait
