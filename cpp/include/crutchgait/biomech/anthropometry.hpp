// Body segment parameters of de Leva (1996, J Biomech 29:1223-1230), Table 4: the adjusted
// Zatsiorsky-Seluyanov values for young adult males and females. Scales the table to a subject's height and
// mass: segment lengths, masses, centre-of-mass positions and principal moments of inertia.
#pragma once

#include <string>
#include <vector>

namespace crutchgait::biomech {

enum class Sex { Female, Male };

/// The rows of de Leva's Table 4 (upper half: primary segment definitions; lower half: alternative
/// endpoints of the same segments, same masses).
enum class DeLevaSegment {
  Head,                      ///< VERT -> MIDG (vertex -> mid-gonion)
  Trunk,                     ///< SUPR -> MIDH (suprasternale -> mid hip-joint-centres)
  UpperTrunk,                ///< SUPR -> XYPH
  MidTrunk,                  ///< XYPH -> OMPH
  LowerTrunk,                ///< OMPH -> MIDH
  UpperArm,                  ///< SJC -> EJC
  Forearm,                   ///< EJC -> WJC
  Hand,                      ///< WJC -> MET3
  Thigh,                     ///< HJC -> KJC
  Shank,                     ///< KJC -> LMAL (lateral malleolus)
  Foot,                      ///< HEEL -> TTIP (toe tip)
  HeadToCervicale,           ///< VERT -> CERV (C7)
  TrunkFromCervicale,        ///< CERV -> MIDH
  TrunkFromShoulders,        ///< MIDS (mid shoulder-joint-centres) -> MIDH
  UpperTrunkFromCervicale,   ///< CERV -> XYPH
  ForearmToStyloid,          ///< EJC -> STYL (radial styloid)
  HandToFingertip,           ///< WJC -> DAC3 (3rd dactylion)
  HandStyloidToFingertip,    ///< STYL -> DAC3
  HandStyloidToMetacarpale,  ///< STYL -> MET3
  ShankToAnkle,              ///< KJC -> AJC (ankle joint centre)
  ShankToSphyrion,           ///< KJC -> SPHY
};

/// One row of Table 4 for one sex, as printed (percentages).
struct DeLevaRow {
  const char* name;
  const char* origin;     ///< first-named endpoint
  const char* other;      ///< second endpoint
  double length_m;        ///< mean length in de Leva's reference sample
  double mass_percent;    ///< % of body mass
  double com_percent;     ///< CoM position, % of length, as printed
  double r_sagittal;      ///< radius of gyration about the antero-posterior axis, % of length
  double r_transverse;    ///< ... about the medio-lateral axis
  double r_longitudinal;  ///< ... about the long axis
};

/// Stature of de Leva's reference sample [m] (male 1.741, female 1.735); L/H ratios are lengths over this.
double deLevaReferenceStature(Sex sex);
const DeLevaRow& deLevaRow(DeLevaSegment segment, Sex sex);

/// Length over stature (L/H) of a segment.
double deLevaLengthRatio(DeLevaSegment segment, Sex sex);

/// Centre of mass as a fraction of the length measured from the row's origin (first-named endpoint).
/// Equals com_percent / 100 for every row except the upper arm, whose printed value we read as measured
/// from the elbow (see docs/models.md, "Upper-arm and forearm CoM origin"): 1 - 0.5772 (male).
double deLevaComFromOrigin(DeLevaSegment segment, Sex sex);

/// The segments that partition the whole body: head, the three trunk parts, and per side upper arm,
/// forearm, hand, thigh, shank, foot (each listed once; the limbs count twice).
std::vector<DeLevaSegment> deLevaBodyPartition();

/// Mass fraction of a segment, normalised so that the partition adds up to exactly 1 (de Leva's female
/// percentages add up to 99.99 %).
double deLevaMassFraction(DeLevaSegment segment, Sex sex);

/// A segment scaled to a subject.
struct SegmentParameters {
  std::string name;
  double length = 0.0;           ///< [m]
  double mass = 0.0;             ///< [kg]
  double com_from_origin = 0.0;  ///< CoM distance from the origin endpoint along the segment [m]
  /// Principal moments about the CoM [kg m^2], named after Table 4's radius columns. For upright segments
  /// "sagittal" is the antero-posterior axis, "transverse" the medio-lateral one; for the foot the long axis
  /// is antero-posterior (docs/models.md gives the axis mapping the human model uses).
  double inertia_sagittal = 0.0;
  double inertia_transverse = 0.0;
  double inertia_longitudinal = 0.0;
};

/// Scale one Table-4 row: length = (L/H) * height * length_scale, mass = fraction * body mass,
/// I = mass * (r * length)^2. `length_scale` lets a model adjust lengths (e.g. so a stack of segments adds
/// up to the stature) while keeping the table's proportions.
SegmentParameters segmentParameters(DeLevaSegment segment, Sex sex, double height_m, double mass_kg,
                                    double length_scale = 1.0);

}  // namespace crutchgait::biomech
