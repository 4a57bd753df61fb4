#include "crutchgait/biomech/anthropometry.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace crutchgait::biomech {

namespace {

constexpr int kRows = 21;

// de Leva 1996, Table 4, read in a third-party transcription and cross-checked against biobuddy
// (docs/sources.md). Order = DeLevaSegment.
// name, origin, other, length [m], mass %, CoM % (printed), r_sag %, r_trans %, r_long %
constexpr DeLevaRow kMale[kRows] = {
    {"head", "VERT", "MIDG", 0.2033, 6.94, 59.76, 36.2, 37.6, 31.2},
    {"trunk", "SUPR", "MIDH", 0.5319, 43.46, 44.86, 37.2, 34.7, 19.1},
    {"upper trunk", "SUPR", "XYPH", 0.1707, 15.96, 29.99, 71.6, 45.4, 65.9},
    {"mid trunk", "XYPH", "OMPH", 0.2155, 16.33, 45.02, 48.2, 38.3, 46.8},
    {"lower trunk", "OMPH", "MIDH", 0.1457, 11.17, 61.15, 61.5, 55.1, 58.7},
    {"upper arm", "SJC", "EJC", 0.2817, 2.71, 57.72, 28.5, 26.9, 15.8},
    {"forearm", "EJC", "WJC", 0.2689, 1.62, 45.74, 27.6, 26.5, 12.1},
    {"hand", "WJC", "MET3", 0.0862, 0.61, 79.00, 62.8, 51.3, 40.1},
    {"thigh", "HJC", "KJC", 0.4222, 14.16, 40.95, 32.9, 32.9, 14.9},
    {"shank", "KJC", "LMAL", 0.4340, 4.33, 44.59, 25.5, 24.9, 10.3},
    {"foot", "HEEL", "TTIP", 0.2581, 1.37, 44.15, 25.7, 24.5, 12.4},
    {"head (to C7)", "VERT", "CERV", 0.2429, 6.94, 50.02, 30.3, 31.5, 26.1},
    {"trunk (from C7)", "CERV", "MIDH", 0.6033, 43.46, 51.38, 32.8, 30.6, 16.9},
    {"trunk (from shoulders)", "MIDS", "MIDH", 0.5155, 43.46, 43.10, 38.4, 35.8, 19.7},
    {"upper trunk (from C7)", "CERV", "XYPH", 0.2421, 15.96, 50.66, 50.5, 32.0, 46.5},
    {"forearm (to styloid)", "EJC", "STYL", 0.2669, 1.62, 46.08, 27.8, 26.7, 12.2},
    {"hand (to fingertip)", "WJC", "DAC3", 0.1879, 0.61, 36.24, 28.8, 23.5, 18.4},
    {"hand (styloid to fingertip)", "STYL", "DAC3", 0.1899, 0.61, 36.91, 28.5, 23.3, 18.2},
    {"hand (styloid to metacarpale)", "STYL", "MET3", 0.0882, 0.61, 79.48, 61.4, 50.2, 39.2},
    {"shank (to ankle centre)", "KJC", "AJC", 0.4403, 4.33, 43.95, 25.1, 24.6, 10.2},
    {"shank (to sphyrion)", "KJC", "SPHY", 0.4277, 4.33, 45.24, 25.8, 25.3, 10.5},
};

constexpr DeLevaRow kFemale[kRows] = {
    {"head", "VERT", "MIDG", 0.2002, 6.68, 58.94, 33.0, 35.9, 31.8},
    {"trunk", "SUPR", "MIDH", 0.5293, 42.57, 41.51, 35.7, 33.9, 17.1},
    {"upper trunk", "SUPR", "XYPH", 0.1425, 15.45, 20.77, 74.6, 50.2, 71.8},
    {"mid trunk", "XYPH", "OMPH", 0.2053, 14.65, 45.12, 43.3, 35.4, 41.5},
    {"lower trunk", "OMPH", "MIDH", 0.1815, 12.47, 49.20, 43.3, 40.2, 44.4},
    {"upper arm", "SJC", "EJC", 0.2751, 2.55, 57.54, 27.8, 26.0, 14.8},
    {"forearm", "EJC", "WJC", 0.2643, 1.38, 45.59, 26.1, 25.7, 9.4},
    {"hand", "WJC", "MET3", 0.0780, 0.56, 74.74, 53.1, 45.4, 33.5},
    {"thigh", "HJC", "KJC", 0.3685, 14.78, 36.12, 36.9, 36.4, 16.2},
    {"shank", "KJC", "LMAL", 0.4323, 4.81, 44.16, 27.1, 26.7, 9.3},
    {"foot", "HEEL", "TTIP", 0.2283, 1.29, 40.14, 29.9, 27.9, 13.9},
    {"head (to C7)", "VERT", "CERV", 0.2437, 6.68, 48.41, 27.1, 29.5, 26.1},
    {"trunk (from C7)", "CERV", "MIDH", 0.6148, 42.57, 49.64, 30.7, 29.2, 14.7},
    {"trunk (from shoulders)", "MIDS", "MIDH", 0.4979, 42.57, 37.82, 37.9, 36.1, 18.2},
    {"upper trunk (from C7)", "CERV", "XYPH", 0.2280, 15.45, 50.50, 46.6, 31.4, 44.9},
    {"forearm (to styloid)", "EJC", "STYL", 0.2624, 1.38, 45.92, 26.3, 25.9, 9.5},
    {"hand (to fingertip)", "WJC", "DAC3", 0.1701, 0.56, 34.27, 24.4, 20.8, 15.4},
    {"hand (styloid to fingertip)", "STYL", "DAC3", 0.1720, 0.56, 35.02, 24.1, 20.6, 15.2},
    {"hand (styloid to metacarpale)", "STYL", "MET3", 0.0799, 0.56, 75.34, 51.9, 44.3, 32.7},
    {"shank (to ankle centre)", "KJC", "AJC", 0.4386, 4.81, 43.52, 26.7, 26.3, 9.2},
    {"shank (to sphyrion)", "KJC", "SPHY", 0.4260, 4.81, 44.81, 27.5, 27.1, 9.4},
};

double partitionPercent(Sex sex) {
  double sum = 0.0;
  for (DeLevaSegment s : deLevaBodyPartition()) {
    const bool limb = s >= DeLevaSegment::UpperArm && s <= DeLevaSegment::Foot;
    sum += (limb ? 2.0 : 1.0) * deLevaRow(s, sex).mass_percent;
  }
  return sum;
}

}  // namespace

double deLevaReferenceStature(Sex sex) {
  return sex == Sex::Male ? 1.741 : 1.735;
}

const DeLevaRow& deLevaRow(DeLevaSegment segment, Sex sex) {
  const int i = static_cast<int>(segment);
  if (i < 0 || i >= kRows)
    throw std::invalid_argument("deLevaRow: segment index " + std::to_string(i) + " out of range");
  return sex == Sex::Male ? kMale[i] : kFemale[i];
}

double deLevaLengthRatio(DeLevaSegment segment, Sex sex) {
  return deLevaRow(segment, sex).length_m / deLevaReferenceStature(sex);
}

double deLevaComFromOrigin(DeLevaSegment segment, Sex sex) {
  const double printed = deLevaRow(segment, sex).com_percent / 100.0;
  // The printed upper-arm value (57.7 %) is read as measured from the elbow: from the shoulder it would put
  // the CoM distal of mid-segment, against every other data set and the proximally heavy upper arm.
  return segment == DeLevaSegment::UpperArm ? 1.0 - printed : printed;
}

std::vector<DeLevaSegment> deLevaBodyPartition() {
  return {DeLevaSegment::Head,       DeLevaSegment::UpperTrunk, DeLevaSegment::MidTrunk,
          DeLevaSegment::LowerTrunk, DeLevaSegment::UpperArm,   DeLevaSegment::Forearm,
          DeLevaSegment::Hand,       DeLevaSegment::Thigh,      DeLevaSegment::Shank,
          DeLevaSegment::Foot};
}

double deLevaMassFraction(DeLevaSegment segment, Sex sex) {
  return deLevaRow(segment, sex).mass_percent / partitionPercent(sex);
}

SegmentParameters segmentParameters(DeLevaSegment segment, Sex sex, double height_m, double mass_kg,
                                    double length_scale) {
  if (!(height_m > 0.0 && std::isfinite(height_m)))
    throw std::invalid_argument("segmentParameters: height " + std::to_string(height_m) + " m must be > 0");
  if (!(mass_kg > 0.0 && std::isfinite(mass_kg)))
    throw std::invalid_argument("segmentParameters: mass " + std::to_string(mass_kg) + " kg must be > 0");
  if (!(length_scale > 0.0 && std::isfinite(length_scale)))
    throw std::invalid_argument("segmentParameters: length_scale " + std::to_string(length_scale) +
                                " must be > 0");
  const DeLevaRow& row = deLevaRow(segment, sex);
  SegmentParameters p;
  p.name = row.name;
  p.length = deLevaLengthRatio(segment, sex) * height_m * length_scale;
  p.mass = deLevaMassFraction(segment, sex) * mass_kg;
  p.com_from_origin = deLevaComFromOrigin(segment, sex) * p.length;
  auto moment = [&](double radius_percent) {
    const double r = radius_percent / 100.0 * p.length;
    return p.mass * r * r;
  };
  p.inertia_sagittal = moment(row.r_sagittal);
  p.inertia_transverse = moment(row.r_transverse);
  p.inertia_longitudinal = moment(row.r_longitudinal);
  return p;
}

}  // namespace crutchgait::biomech
