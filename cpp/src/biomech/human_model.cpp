#include "crutchgait/biomech/human_model.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "crutchgait/user_error.hpp"

namespace crutchgait::biomech {

using multibody::BodySpec;
using multibody::JointSpec;
using multibody::JointStepSpec;
using multibody::Mat3;
using multibody::ModelSpec;
using multibody::MotionType;
using multibody::PointSpec;
using multibody::Vec3;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// Geometry that de Leva's Table 4 does not give (sources and status in docs/models.md).
constexpr double kAnkleHeightRatio = 0.039;            // Winter 2009, Fig. 4.1
constexpr double kHeelBehindAnkleRatio = 6.0 / 180.0;  // gait2d manual (van den Bogert 2010)
constexpr double kFootWidthRatio = 0.055;              // Winter 2009, Fig. 4.1
constexpr double kHipHalfWidthRatio = 0.0835 / 1.80;   // assumption: OpenSim gait2392 hip offset / stature
constexpr double kShoulderHalfWidthRatio = 0.10;       // assumption
constexpr double kMtpFromHeel = 0.72;                  // assumption: MTP joint at 72 % of heel->toe tip
constexpr double kToeMassFraction = 0.14;              // assumption: toes' share of the foot mass
constexpr double kHeelRadius = 0.032;                  // Falisse et al. 2019 sphere radius
constexpr double kBallRadius = 0.025;                  // assumption
constexpr double kToeRadius = 0.020;                   // assumption
constexpr double kPlanarShoulderAdduction = -20.0 * kDeg;  // 2D: arms abducted 20 deg (tips ~0.25-0.3 m out)
constexpr double kCrutchShaftAngle = 20.0 * kDeg;          // mid of the clinical 15-30 deg elbow flexion
constexpr double kCrutchTipRadius = 0.020;                 // assumption: no published crutch-tip data
constexpr double kCrutchTubeRadius = 0.011;                // assumption: 22 mm aluminium tube

/// Coordinates become free from this variant on.
enum class FreeFrom { D2, D2_5, D3, Never };

bool isFree(FreeFrom level, Dimension d) {
  switch (level) {
    case FreeFrom::D2:
      return true;
    case FreeFrom::D2_5:
      return d != Dimension::D2;
    case FreeFrom::D3:
      return d == Dimension::D3;
    case FreeFrom::Never:
      return false;
  }
  return false;
}

/// Vertical dimensions of the standing subject. De Leva's sample means do not add up exactly to stature
/// (male +2.0 %, female -0.1 % with the ankle height below), so the stack is scaled to the subject height.
struct StandingStack {
  double scale;
  double ankle_height, shank, thigh;
  double lower_trunk, mid_trunk, upper_trunk, head;
  double vertex_above_hip, shoulders_above_hip;
  double hip_height;
};

StandingStack standingStack(const Subject& s) {
  auto ratio = [&](DeLevaSegment seg) { return deLevaLengthRatio(seg, s.sex); };
  const double natural = kAnkleHeightRatio + ratio(DeLevaSegment::ShankToAnkle) +
                         ratio(DeLevaSegment::Thigh) + ratio(DeLevaSegment::HeadToCervicale) +
                         ratio(DeLevaSegment::TrunkFromCervicale);
  StandingStack st{};
  st.scale = 1.0 / natural;
  const double h = s.height_m * st.scale;
  st.ankle_height = kAnkleHeightRatio * h;
  st.shank = ratio(DeLevaSegment::ShankToAnkle) * h;
  st.thigh = ratio(DeLevaSegment::Thigh) * h;
  st.lower_trunk = ratio(DeLevaSegment::LowerTrunk) * h;
  st.mid_trunk = ratio(DeLevaSegment::MidTrunk) * h;
  st.upper_trunk = ratio(DeLevaSegment::UpperTrunk) * h;
  st.head = ratio(DeLevaSegment::Head) * h;
  st.vertex_above_hip =
      (ratio(DeLevaSegment::HeadToCervicale) + ratio(DeLevaSegment::TrunkFromCervicale)) * h;
  st.shoulders_above_hip = ratio(DeLevaSegment::TrunkFromShoulders) * h;
  st.hip_height = st.ankle_height + st.shank + st.thigh;
  return st;
}

void checkSubject(const Subject& s) {
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument("subject '" + s.name + "': " + what);
  };
  if (!(std::isfinite(s.height_m) && s.height_m >= 1.0 && s.height_m <= 2.3))
    fail("height_m " + std::to_string(s.height_m) + " must be in [1.0, 2.3] m (adult de Leva scaling)");
  if (!(std::isfinite(s.mass_kg) && s.mass_kg >= 20.0 && s.mass_kg <= 250.0))
    fail("mass_kg " + std::to_string(s.mass_kg) + " must be in [20, 250] kg");
}

// ---- rigid-body bookkeeping -------------------------------------------------------------------------

struct MassPart {
  double mass = 0.0;
  Vec3 com = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();  ///< about com
};

/// m (|d|^2 1 - d d^T): inertia of a point mass at offset d; exactly symmetric in floating point.
Mat3 pointInertia(double m, const Vec3& d) {
  return m * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
}

MassPart combine(const std::vector<MassPart>& parts) {
  MassPart total;
  for (const MassPart& p : parts) {
    total.mass += p.mass;
    total.com += p.mass * p.com;
  }
  total.com /= total.mass;
  for (const MassPart& p : parts) total.inertia += p.inertia + pointInertia(p.mass, p.com - total.com);
  return total;
}

/// A de Leva segment hanging from `origin` straight down (-y): long axis y, antero-posterior axis x
/// ("sagittal" radius), medio-lateral axis z ("transverse" radius).
MassPart uprightSegment(const SegmentParameters& p, const Vec3& origin) {
  MassPart part;
  part.mass = p.mass;
  part.com = origin - Vec3(0.0, p.com_from_origin, 0.0);
  part.inertia = Vec3(p.inertia_sagittal, p.inertia_longitudinal, p.inertia_transverse).asDiagonal();
  return part;
}

MassPart box(double mass, const Vec3& com, const Vec3& size) {
  const Vec3 s2 = size.cwiseProduct(size);
  MassPart part;
  part.mass = mass;
  part.com = com;
  part.inertia = (mass / 12.0 * Vec3(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y())).asDiagonal();
  return part;
}

BodySpec body(const std::string& name, const MassPart& part) {
  BodySpec b;
  b.name = name;
  b.mass = part.mass;
  b.com = part.com;
  b.inertia = part.inertia;
  return b;
}

// ---- numbers in the model files ------------------------------------------------------------------

/// Nine significant digits: the model files stay readable; the change (< 5e-10 relative) is far below
/// the accuracy of any anthropometric table.
double tidy(double x) {
  if (x == 0.0) return 0.0;  // also turns -0 (mirrored axes) into 0
  if (!std::isfinite(x)) return x;
  char buffer[40];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::general, 9).ptr;
  double y = 0.0;
  std::from_chars(buffer, end, y);
  return y;
}

void tidy(Vec3& v) {
  for (int i = 0; i < 3; ++i) v[i] = tidy(v[i]);
}

void tidy(Mat3& m) {
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) m(i, j) = m(j, i) = tidy(m(i, j));
}

void tidy(ModelSpec& spec) {
  for (BodySpec& b : spec.bodies) {
    b.mass = tidy(b.mass);
    tidy(b.com);
    tidy(b.inertia);
  }
  for (JointSpec& j : spec.joints) {
    tidy(j.location_in_parent);
    tidy(j.orientation_in_parent);
    tidy(j.location_in_child);
    tidy(j.orientation_in_child);
    for (JointStepSpec& s : j.steps) {
      tidy(s.axis);
      s.value = tidy(s.value);
      s.default_value = tidy(s.default_value);
    }
  }
  for (PointSpec& p : spec.points) {
    tidy(p.location);
    p.radius = tidy(p.radius);
  }
}

// ---- the builder ---------------------------------------------------------------------------------

struct Side {
  std::string suffix;
  double mirror;  ///< +1 right (z points laterally), -1 left
};

class HumanModelBuilder {
 public:
  HumanModelBuilder(const Subject& subject, Dimension dimension, const CrutchOptions& crutch,
                    const HumanModelOptions& options)
      : subject_(subject),
        dimension_(dimension),
        crutch_(crutch),
        options_(options),
        stack_(standingStack(subject)) {}

  ModelSpec build() {
    spec_.name = (subject_.name.empty() ? "subject" : subject_.name) + "_" + dimensionName(dimension_);
    addPelvisAndTorso();
    for (const Side& side : {Side{"_r", 1.0}, Side{"_l", -1.0}}) {
      addLeg(side);
      addArm(side);
    }
    tidy(spec_);
    return spec_;
  }

 private:
  SegmentParameters segment(DeLevaSegment seg, bool in_stack) const {
    return segmentParameters(seg, subject_.sex, subject_.height_m, subject_.mass_kg,
                             in_stack ? stack_.scale : 1.0);
  }

  JointStepSpec step(MotionType type, const Vec3& axis, const std::string& coordinate, double lower,
                     double upper, FreeFrom free_from, double locked_value = 0.0,
                     double default_value = 0.0) {
    JointStepSpec s;
    s.type = type;
    s.axis = axis;
    if (isFree(free_from, dimension_)) {
      s.coordinate = coordinate;
      s.lower = lower;
      s.upper = upper;
      s.default_value = default_value;
    } else {
      s.value = locked_value;
    }
    return s;
  }

  JointStepSpec rotation(const Vec3& axis, const std::string& coordinate, double lower_deg, double upper_deg,
                         FreeFrom free_from, double locked_value = 0.0) {
    return step(MotionType::Rotation, axis, coordinate, lower_deg * kDeg, upper_deg * kDeg, free_from,
                locked_value);
  }

  void addJoint(const std::string& name, const std::string& parent, const std::string& child,
                const Vec3& location_in_parent, std::vector<JointStepSpec> steps,
                const Vec3& orientation_in_parent = Vec3::Zero()) {
    JointSpec j;
    j.name = name;
    j.parent = parent;
    j.child = child;
    j.location_in_parent = location_in_parent;
    j.orientation_in_parent = orientation_in_parent;
    j.steps = std::move(steps);
    spec_.joints.push_back(std::move(j));
  }

  void addPoint(const std::string& name, const std::string& body, const Vec3& location, double radius = 0.0) {
    spec_.points.push_back(PointSpec{name, body, location, radius});
  }

  // Pelvis frame: origin at the mid hip-joint centres (MIDH); torso frame: origin at the lumbar joint, at
  // the omphalion level (OMPH). All body frames are parallel to the world in the default pose.
  void addPelvisAndTorso() {
    const SegmentParameters lower = segment(DeLevaSegment::LowerTrunk, true);
    spec_.bodies.push_back(body("pelvis", uprightSegment(lower, Vec3(0.0, stack_.lower_trunk, 0.0))));

    const SegmentParameters mid = segment(DeLevaSegment::MidTrunk, true);
    const SegmentParameters upper = segment(DeLevaSegment::UpperTrunk, true);
    const SegmentParameters head = segment(DeLevaSegment::Head, true);
    const double vertex = stack_.vertex_above_hip - stack_.lower_trunk;
    spec_.bodies.push_back(
        body("torso", combine({uprightSegment(mid, Vec3(0.0, stack_.mid_trunk, 0.0)),
                               uprightSegment(upper, Vec3(0.0, mid.length + upper.length, 0.0)),
                               uprightSegment(head, Vec3(0.0, vertex, 0.0))})));

    const Vec3 ex = Vec3::UnitX(), ey = Vec3::UnitY(), ez = Vec3::UnitZ();
    std::vector<JointStepSpec> root;
    // ground -> pelvis: translations in the ground frame, then tilt (z), list (x), rotation (y).
    root.push_back(step(MotionType::Translation, ex, "pelvis_tx", -10.0, 10.0, FreeFrom::D2));
    root.push_back(
        step(MotionType::Translation, ey, "pelvis_ty", -1.0, 2.0, FreeFrom::D2, 0.0, stack_.hip_height));
    root.push_back(step(MotionType::Translation, ez, "pelvis_tz", -3.0, 3.0, FreeFrom::D3));
    root.push_back(rotation(ez, "pelvis_tilt", -90.0, 90.0, FreeFrom::D2));
    root.push_back(rotation(ex, "pelvis_list", -45.0, 45.0, FreeFrom::D3));
    root.push_back(rotation(ey, "pelvis_rotation", -90.0, 90.0, FreeFrom::D3));
    addJoint("ground_pelvis", "ground", "pelvis", Vec3::Zero(), std::move(root));

    addJoint("back", "pelvis", "torso", Vec3(0.0, stack_.lower_trunk, 0.0),
             {rotation(ez, "lumbar_extension", -60.0, 30.0, FreeFrom::D2),
              rotation(ex, "lumbar_bending", -30.0, 30.0, FreeFrom::D2_5),
              rotation(ey, "lumbar_rotation", -40.0, 40.0, FreeFrom::D2_5)});
    addPoint("lumbar_centre", "torso", Vec3::Zero());
    addPoint("vertex", "torso", Vec3(0.0, vertex, 0.0));
  }

  // Femur, tibia, calcn (foot without toes) and toes; frames at the proximal joint centre.
  void addLeg(const Side& side) {
    const std::string& s = side.suffix;
    const double m = side.mirror;
    const Vec3 ex = Vec3::UnitX(), ey = Vec3::UnitY(), ez = Vec3::UnitZ();
    const SegmentParameters thigh = segment(DeLevaSegment::Thigh, true);
    const SegmentParameters shank = segment(DeLevaSegment::ShankToAnkle, true);
    const SegmentParameters foot = segment(DeLevaSegment::Foot, false);

    spec_.bodies.push_back(body("femur" + s, uprightSegment(thigh, Vec3::Zero())));
    addJoint("hip" + s, "pelvis", "femur" + s, Vec3(0.0, 0.0, m * kHipHalfWidthRatio * subject_.height_m),
             {rotation(ez, "hip_flexion" + s, -30.0, 120.0, FreeFrom::D2),
              rotation(m * ex, "hip_adduction" + s, -50.0, 30.0, FreeFrom::D3),
              rotation(m * ey, "hip_rotation" + s, -40.0, 40.0, FreeFrom::D3)});
    addPoint("hip_centre" + s, "femur" + s, Vec3::Zero());

    spec_.bodies.push_back(body("tibia" + s, uprightSegment(shank, Vec3::Zero())));
    addJoint("knee" + s, "femur" + s, "tibia" + s, Vec3(0.0, -stack_.thigh, 0.0),
             {rotation(ez, "knee_angle" + s, -120.0, 10.0, FreeFrom::D2)});
    addPoint("knee_centre" + s, "tibia" + s, Vec3::Zero());

    // Foot in the calcn frame (origin at the ankle joint centre); the ground is at y = -ankle height.
    const double ground = -stack_.ankle_height;
    const double heel = -kHeelBehindAnkleRatio * subject_.height_m;
    const double toe_tip = heel + foot.length;
    const double mtp = heel + kMtpFromHeel * foot.length;
    const double mtp_height = kBallRadius;  // MTP axis at the height of the ball-sphere centres
    const double width = kFootWidthRatio * subject_.height_m;
    MassPart whole;
    whole.mass = foot.mass;
    whole.com = Vec3(heel + foot.com_from_origin, 0.5 * ground, 0.0);
    // Long axis antero-posterior (x); "sagittal" radius about the vertical, "transverse" about z.
    whole.inertia =
        Vec3(foot.inertia_longitudinal, foot.inertia_sagittal, foot.inertia_transverse).asDiagonal();
    const double toe_length = toe_tip - mtp;
    const MassPart toes =
        box(kToeMassFraction * foot.mass, Vec3(mtp + 0.5 * toe_length, ground + 0.5 * mtp_height, 0.0),
            Vec3(toe_length, mtp_height, 0.8 * width));
    MassPart calcn;
    calcn.mass = whole.mass - toes.mass;
    calcn.com = (whole.mass * whole.com - toes.mass * toes.com) / calcn.mass;
    calcn.inertia = whole.inertia - toes.inertia - pointInertia(toes.mass, toes.com - whole.com) -
                    pointInertia(calcn.mass, calcn.com - whole.com);

    spec_.bodies.push_back(body("calcn" + s, calcn));
    addJoint("ankle" + s, "tibia" + s, "calcn" + s, Vec3(0.0, -stack_.shank, 0.0),
             {rotation(ez, "ankle_angle" + s, -50.0, 30.0, FreeFrom::D2),
              rotation(m * ex, "subtalar_angle" + s, -20.0, 30.0, FreeFrom::D3)});
    addPoint("ankle_centre" + s, "calcn" + s, Vec3::Zero());
    addPoint("heel" + s, "calcn" + s, Vec3(heel + kHeelRadius, ground + kHeelRadius, 0.0), kHeelRadius);
    addPoint("ball_med" + s, "calcn" + s, Vec3(mtp, ground + kBallRadius, -m * 0.3 * width), kBallRadius);
    addPoint("ball_lat" + s, "calcn" + s, Vec3(mtp, ground + kBallRadius, m * 0.3 * width), kBallRadius);

    const Vec3 mtp_centre(mtp, ground + mtp_height, 0.0);
    MassPart toes_local = toes;
    toes_local.com -= mtp_centre;
    spec_.bodies.push_back(body("toes" + s, toes_local));
    addJoint("mtp" + s, "calcn" + s, "toes" + s, mtp_centre,
             {rotation(ez, "mtp_angle" + s, -30.0, 60.0, FreeFrom::D2)});
    addPoint("mtp_centre" + s, "toes" + s, Vec3::Zero());
    addPoint("toe" + s, "toes" + s, Vec3(toe_tip - kToeRadius, ground + kToeRadius, 0.0) - mtp_centre,
             kToeRadius);
    addPoint("toe_tip" + s, "toes" + s, Vec3(toe_tip, ground, 0.0) - mtp_centre);
  }

  // Humerus, forearm (ulna and radius as one body), hand and the crutch welded to the hand at the grip.
  void addArm(const Side& side) {
    const std::string& s = side.suffix;
    const double m = side.mirror;
    const Vec3 ex = Vec3::UnitX(), ey = Vec3::UnitY(), ez = Vec3::UnitZ();
    const SegmentParameters upper_arm = segment(DeLevaSegment::UpperArm, false);
    const SegmentParameters forearm = segment(DeLevaSegment::Forearm, false);
    const SegmentParameters hand = segment(DeLevaSegment::Hand, false);
    const double planar_adduction = kPlanarShoulderAdduction;

    spec_.bodies.push_back(body("humerus" + s, uprightSegment(upper_arm, Vec3::Zero())));
    const Vec3 shoulder(0.0, stack_.shoulders_above_hip - stack_.lower_trunk,
                        m * kShoulderHalfWidthRatio * subject_.height_m);
    // Flexion first: in 2D the locked adduction and rotation follow it, so the flexion axis stays || z.
    addJoint("shoulder" + s, "torso", "humerus" + s, shoulder,
             {rotation(ez, "arm_flex" + s, -90.0, 180.0, FreeFrom::D2),
              rotation(m * ex, "arm_add" + s, -80.0, 30.0, FreeFrom::D2_5, planar_adduction),
              rotation(m * ey, "arm_rot" + s, -90.0, 90.0, FreeFrom::D2_5)});
    addPoint("shoulder_centre" + s, "humerus" + s, Vec3::Zero());

    spec_.bodies.push_back(body("forearm" + s, uprightSegment(forearm, Vec3::Zero())));
    std::vector<JointStepSpec> elbow;
    if (dimension_ == Dimension::D2) {
      // Undo the fixed abduction at the elbow so that the elbow axis, and all that hangs from it, stays
      // parallel to world z: the forearm and crutch hang in a parasagittal plane beside the body.
      JointStepSpec undo;
      undo.axis = m * ex;
      undo.value = -planar_adduction;
      elbow.push_back(undo);
    }
    elbow.push_back(rotation(ez, "elbow_flex" + s, 0.0, 150.0, FreeFrom::D2));
    elbow.push_back(rotation(m * ey, "pro_sup" + s, -90.0, 90.0, FreeFrom::D2_5));
    addJoint("elbow" + s, "humerus" + s, "forearm" + s, Vec3(0.0, -upper_arm.length, 0.0), std::move(elbow));
    addPoint("elbow_centre" + s, "forearm" + s, Vec3::Zero());

    spec_.bodies.push_back(body("hand" + s, uprightSegment(hand, Vec3::Zero())));
    std::vector<JointStepSpec> wrist;
    if (options_.free_wrists) {
      wrist.push_back(rotation(m * ex, "wrist_flex" + s, -70.0, 70.0, FreeFrom::D3));
      wrist.push_back(rotation(ez, "wrist_dev" + s, -35.0, 25.0, FreeFrom::D3));
    }
    addJoint("wrist" + s, "forearm" + s, "hand" + s, Vec3(0.0, -forearm.length, 0.0), std::move(wrist));
    addPoint("wrist_centre" + s, "hand" + s, Vec3::Zero());

    addCrutch(side, hand.length);
  }

  // Crutch frame: origin at the handgrip, y up the shaft. The shaft leans back by kCrutchShaftAngle from
  // the hand axis, so it is vertical when the elbow is flexed by that angle with the upper arm hanging.
  void addCrutch(const Side& side, double hand_length) {
    const std::string& s = side.suffix;
    const double length = crutchLength();
    MassPart shaft;
    shaft.mass = crutch_.mass_kg;
    shaft.com = Vec3(0.0, -0.5 * length, 0.0);
    const double transverse = crutch_.mass_kg * length * length / 12.0;
    const double axial = crutch_.mass_kg * kCrutchTubeRadius * kCrutchTubeRadius;
    shaft.inertia = Vec3(transverse, axial, transverse).asDiagonal();
    spec_.bodies.push_back(body("crutch" + s, shaft));
    addJoint("crutch_grip" + s, "hand" + s, "crutch" + s, Vec3(0.0, -hand_length, 0.0), {},
             Vec3(0.0, 0.0, -kCrutchShaftAngle));
    const double tip = -(length - kCrutchTipRadius);
    addPoint("grip" + s, "crutch" + s, Vec3::Zero());
    addPoint("crutch_tip" + s, "crutch" + s, Vec3(0.0, tip, 0.0), kCrutchTipRadius);
    addPoint("crutch_axis" + s, "crutch" + s, Vec3(0.0, tip + crutch_.axis_point_height_m, 0.0));
  }

  double crutchLength() const {
    return crutch_.length_m == 0.0 ? defaultCrutchLength(subject_) : crutch_.length_m;
  }

  Subject subject_;
  Dimension dimension_;
  CrutchOptions crutch_;
  HumanModelOptions options_;
  StandingStack stack_;
  ModelSpec spec_;
};

void checkOptions(const Subject& subject, Dimension dimension, const CrutchOptions& c,
                  const HumanModelOptions& o) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("crutch options: " + what); };
  if (!(std::isfinite(c.length_m) && c.length_m >= 0.0))
    fail("length_m " + std::to_string(c.length_m) + " must be >= 0 (0 = default from height)");
  const double length = c.length_m == 0.0 ? defaultCrutchLength(subject) : c.length_m;
  if (c.length_m != 0.0 && (c.length_m < 0.4 || c.length_m > 1.5))
    fail("length_m " + std::to_string(c.length_m) + " must be in [0.4, 1.5] m");
  if (!(std::isfinite(c.mass_kg) && c.mass_kg > 0.0 && c.mass_kg <= 5.0))
    fail("mass_kg " + std::to_string(c.mass_kg) + " must be in (0, 5] kg");
  if (!(std::isfinite(c.axis_point_height_m) && c.axis_point_height_m > 0.0 &&
        c.axis_point_height_m < length - kCrutchTipRadius))
    fail("axis_point_height_m " + std::to_string(c.axis_point_height_m) + " must be in (0, " +
         std::to_string(length - kCrutchTipRadius) + ") m, i.e. on the shaft between tip and grip");
  if (o.free_wrists && dimension != Dimension::D3)
    throw std::invalid_argument("human model options: free_wrists is only available in the 3d model, not " +
                                dimensionName(dimension));
}

}  // namespace

// ---- public interface ----------------------------------------------------------------------------

std::vector<std::string> referenceSubjectNames() {
  return {"female_160cm_60kg", "male_185cm_80kg"};
}

Subject referenceSubject(const std::string& name) {
  if (name == "female_160cm_60kg") return Subject{name, 1.60, 60.0, Sex::Female};
  if (name == "male_185cm_80kg") return Subject{name, 1.85, 80.0, Sex::Male};
  std::string valid;
  for (const std::string& n : referenceSubjectNames()) valid += (valid.empty() ? "'" : ", '") + n + "'";
  throw UserError("", "subject", "'" + name + "'", "a reference subject: " + valid);
}

Dimension parseDimension(const std::string& text) {
  std::string t = text;
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
  if (t == "2d") return Dimension::D2;
  if (t == "2.5d") return Dimension::D2_5;
  if (t == "3d") return Dimension::D3;
  throw UserError("", "dimension", "'" + text + "'", "'2d', '2.5d' or '3d'");
}

std::string dimensionName(Dimension dimension) {
  switch (dimension) {
    case Dimension::D2:
      return "2d";
    case Dimension::D2_5:
      return "2.5d";
    case Dimension::D3:
      return "3d";
  }
  throw std::logic_error("dimensionName: invalid Dimension value");
}

double standingPelvisHeight(const Subject& subject) {
  checkSubject(subject);
  return tidy(standingStack(subject).hip_height);
}

double defaultCrutchLength(const Subject& subject) {
  checkSubject(subject);
  const StandingStack st = standingStack(subject);
  const double upper_arm =
      segmentParameters(DeLevaSegment::UpperArm, subject.sex, subject.height_m, subject.mass_kg).length;
  const double forearm =
      segmentParameters(DeLevaSegment::Forearm, subject.sex, subject.height_m, subject.mass_kg).length;
  return st.hip_height + st.shoulders_above_hip - upper_arm - forearm;
}

double planarShoulderAdduction() {
  return kPlanarShoulderAdduction;
}
double crutchShaftAngle() {
  return kCrutchShaftAngle;
}
double crutchTipRadius() {
  return kCrutchTipRadius;
}

ModelSpec buildHumanModelSpec(const Subject& subject, Dimension dimension, const CrutchOptions& crutch) {
  return buildHumanModelSpec(subject, dimension, crutch, HumanModelOptions{});
}

ModelSpec buildHumanModelSpec(const Subject& subject, Dimension dimension, const CrutchOptions& crutch,
                              const HumanModelOptions& options) {
  checkSubject(subject);
  checkOptions(subject, dimension, crutch, options);
  return HumanModelBuilder(subject, dimension, crutch, options).build();
}

}  // namespace crutchgait::biomech
