// The crutch-gait human models: one builder for the 2D (sagittal), 2.5D and 3D variants of a subject with
// two forearm crutches, from height, mass and sex (de Leva 1996 segment parameters). OpenSim-style
// coordinate names and sign conventions; docs/models.md describes segments, joints and assumptions.
#pragma once

#include <string>
#include <vector>

#include "crutchgait/biomech/anthropometry.hpp"
#include "crutchgait/multibody/model.hpp"

namespace crutchgait::biomech {

struct Subject {
  std::string name;
  double height_m;
  double mass_kg;
  Sex sex;
};

enum class Dimension { D2, D2_5, D3 };

struct CrutchOptions {
  double length_m = 0.0;  ///< handgrip -> bottom of the rubber tip; 0 = default from height
  double mass_kg = 0.5;
  double axis_point_height_m = 0.4;  ///< crutch-axis point, up the shaft from the tip point
};

/// Options beyond the common interface.
struct HumanModelOptions {
  bool free_wrists = false;  ///< 3D only: wrist_flex_r/l and wrist_dev_r/l instead of welded wrists
};

/// "female_160cm_60kg" or "male_185cm_80kg"; throws crutchgait::UserError naming the valid names.
Subject referenceSubject(const std::string& name);
std::vector<std::string> referenceSubjectNames();

multibody::ModelSpec buildHumanModelSpec(const Subject& subject, Dimension dimension,
                                         const CrutchOptions& crutch = {});
multibody::ModelSpec buildHumanModelSpec(const Subject& subject, Dimension dimension,
                                         const CrutchOptions& crutch, const HumanModelOptions& options);

/// "2d", "2.5d", "3d" (case-insensitive); throws crutchgait::UserError otherwise.
Dimension parseDimension(const std::string& text);
std::string dimensionName(Dimension dimension);

// Derived quantities of the builder, exposed for documentation, tests and callers that need them.

/// Standing height of the pelvis origin (mid hip-joint centres) = default of pelvis_ty [m].
double standingPelvisHeight(const Subject& subject);
/// Default crutch length: wrist-joint-centre height when standing with the arms hanging (the clinical
/// "handgrip at the wrist crease" fitting rule) [m].
double defaultCrutchLength(const Subject& subject);
/// Shoulder adduction held fixed in the 2D model (negative = abduction) [rad].
double planarShoulderAdduction();
/// Angle of the crutch shaft to the forearm/hand axis in the sagittal plane: the shaft is vertical when
/// the elbow is flexed by this angle with the upper arm hanging [rad].
double crutchShaftAngle();
/// Radius of the rubber crutch-tip sphere centred at crutch_tip_r/l [m].
double crutchTipRadius();

}  // namespace crutchgait::biomech
