// de Leva 1996 Table 4 scaling: mass partition, transcription consistency across the table's alternative
// endpoints, the CoM-origin reading of the arm rows, the inertia formula, bad input.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "crutchgait/biomech/anthropometry.hpp"

using namespace crutchgait::biomech;

namespace {

bool isLimb(DeLevaSegment s) {
  return s >= DeLevaSegment::UpperArm && s <= DeLevaSegment::Foot;
}

/// CoM distance from the origin in metres at de Leva's reference stature.
double comFromOrigin(DeLevaSegment s, Sex sex) {
  return segmentParameters(s, sex, deLevaReferenceStature(sex), 70.0).com_from_origin;
}

}  // namespace

TEST_CASE("segment masses of the body partition add up to the subject mass") {
  for (const Sex sex : {Sex::Male, Sex::Female}) {
    double fraction = 0.0, percent = 0.0, mass = 0.0;
    for (const DeLevaSegment s : deLevaBodyPartition()) {
      const double n = isLimb(s) ? 2.0 : 1.0;
      fraction += n * deLevaMassFraction(s, sex);
      percent += n * deLevaRow(s, sex).mass_percent;
      mass += n * segmentParameters(s, sex, 1.7, 63.5).mass;
    }
    CHECK(fraction == doctest::Approx(1.0).epsilon(1e-14));
    CHECK(mass == doctest::Approx(63.5).epsilon(1e-13));
    // As printed: 100.00 % (male), 99.99 % (female); the fractions are normalised by that sum.
    CHECK(percent == doctest::Approx(sex == Sex::Male ? 100.0 : 99.99).epsilon(1e-12));
    // The single-segment trunk row has the same mass as its three parts.
    CHECK(deLevaRow(DeLevaSegment::Trunk, sex).mass_percent ==
          doctest::Approx(deLevaRow(DeLevaSegment::UpperTrunk, sex).mass_percent +
                          deLevaRow(DeLevaSegment::MidTrunk, sex).mass_percent +
                          deLevaRow(DeLevaSegment::LowerTrunk, sex).mass_percent));
  }
}

TEST_CASE("length ratios match de Leva 1996 Table 4 lengths over the reference statures") {
  CHECK(deLevaLengthRatio(DeLevaSegment::Head, Sex::Male) == doctest::Approx(0.1168).epsilon(5e-4));
  CHECK(deLevaLengthRatio(DeLevaSegment::Trunk, Sex::Male) == doctest::Approx(0.3055).epsilon(5e-4));
  CHECK(deLevaLengthRatio(DeLevaSegment::Thigh, Sex::Male) == doctest::Approx(0.2425).epsilon(5e-4));
  CHECK(deLevaLengthRatio(DeLevaSegment::Shank, Sex::Male) == doctest::Approx(0.2493).epsilon(5e-4));
  CHECK(deLevaLengthRatio(DeLevaSegment::Foot, Sex::Male) == doctest::Approx(0.1482).epsilon(5e-4));
  CHECK(deLevaLengthRatio(DeLevaSegment::UpperArm, Sex::Female) == doctest::Approx(0.1586).epsilon(5e-4));
  CHECK(deLevaLengthRatio(DeLevaSegment::Forearm, Sex::Female) == doctest::Approx(0.1523).epsilon(5e-4));
  CHECK(deLevaLengthRatio(DeLevaSegment::Hand, Sex::Female) == doctest::Approx(0.0450).epsilon(5e-4));
  CHECK(deLevaLengthRatio(DeLevaSegment::ShankToAnkle, Sex::Female) == doctest::Approx(0.2528).epsilon(5e-4));
  CHECK(deLevaLengthRatio(DeLevaSegment::TrunkFromShoulders, Sex::Female) ==
        doctest::Approx(0.2870).epsilon(5e-4));
}

TEST_CASE("rows sharing an origin put the CoM at the same place (transcription check)") {
  for (const Sex sex : {Sex::Male, Sex::Female}) {
    // Head: vertex->mid-gonion and vertex->C7.
    CHECK(comFromOrigin(DeLevaSegment::Head, sex) ==
          doctest::Approx(comFromOrigin(DeLevaSegment::HeadToCervicale, sex)).epsilon(2e-3));
    // Hand: wrist->MET3 and wrist->fingertip.
    CHECK(comFromOrigin(DeLevaSegment::Hand, sex) ==
          doctest::Approx(comFromOrigin(DeLevaSegment::HandToFingertip, sex)).epsilon(5e-3));
    // Trunk: the three parts stacked from the suprasternale give the one-piece trunk's CoM within 5 mm.
    const double ut =
        segmentParameters(DeLevaSegment::UpperTrunk, sex, deLevaReferenceStature(sex), 1).length;
    const double mt = segmentParameters(DeLevaSegment::MidTrunk, sex, deLevaReferenceStature(sex), 1).length;
    const double mu = deLevaMassFraction(DeLevaSegment::UpperTrunk, sex);
    const double mm = deLevaMassFraction(DeLevaSegment::MidTrunk, sex);
    const double ml = deLevaMassFraction(DeLevaSegment::LowerTrunk, sex);
    const double stacked = (mu * comFromOrigin(DeLevaSegment::UpperTrunk, sex) +
                            mm * (ut + comFromOrigin(DeLevaSegment::MidTrunk, sex)) +
                            ml * (ut + mt + comFromOrigin(DeLevaSegment::LowerTrunk, sex))) /
                           (mu + mm + ml);
    CHECK(stacked == doctest::Approx(comFromOrigin(DeLevaSegment::Trunk, sex)).epsilon(0.025));
    CHECK(std::abs(stacked - comFromOrigin(DeLevaSegment::Trunk, sex)) < 0.005);
  }
}

TEST_CASE("arm CoMs: upper arm nearer the shoulder, forearm nearer the elbow") {
  for (const Sex sex : {Sex::Male, Sex::Female}) {
    // Upper arm: printed 57.72 / 57.54 % read as measured from the elbow.
    CHECK(deLevaComFromOrigin(DeLevaSegment::UpperArm, sex) ==
          doctest::Approx(1.0 - deLevaRow(DeLevaSegment::UpperArm, sex).com_percent / 100.0));
    CHECK(deLevaComFromOrigin(DeLevaSegment::UpperArm, sex) < 0.5);
    // Forearm: as printed, from the elbow (origin).
    CHECK(deLevaComFromOrigin(DeLevaSegment::Forearm, sex) ==
          doctest::Approx(deLevaRow(DeLevaSegment::Forearm, sex).com_percent / 100.0));
    CHECK(deLevaComFromOrigin(DeLevaSegment::Forearm, sex) < 0.5);
    // Every other long limb segment already has its CoM proximal of mid-length.
    for (const DeLevaSegment s : {DeLevaSegment::Thigh, DeLevaSegment::Shank, DeLevaSegment::ShankToAnkle})
      CHECK(deLevaComFromOrigin(s, sex) < 0.5);
  }
  CHECK(deLevaComFromOrigin(DeLevaSegment::UpperArm, Sex::Male) == doctest::Approx(0.4228));
}

TEST_CASE("scaled segment: length from L/H, inertia m (r L)^2") {
  const SegmentParameters p = segmentParameters(DeLevaSegment::Thigh, Sex::Female, 1.60, 60.0, 1.01);
  const DeLevaRow& row = deLevaRow(DeLevaSegment::Thigh, Sex::Female);
  const double length = row.length_m / 1.735 * 1.60 * 1.01;
  CHECK(p.length == doctest::Approx(length).epsilon(1e-14));
  CHECK(p.mass == doctest::Approx(60.0 * 14.78 / 99.99).epsilon(1e-14));
  CHECK(p.com_from_origin == doctest::Approx(0.3612 * length).epsilon(1e-14));
  CHECK(p.inertia_sagittal == doctest::Approx(p.mass * std::pow(0.369 * length, 2)).epsilon(1e-14));
  CHECK(p.inertia_transverse == doctest::Approx(p.mass * std::pow(0.364 * length, 2)).epsilon(1e-14));
  CHECK(p.inertia_longitudinal == doctest::Approx(p.mass * std::pow(0.162 * length, 2)).epsilon(1e-14));
}

TEST_CASE("bad subject dimensions are rejected with the value named") {
  CHECK_THROWS_WITH_AS(segmentParameters(DeLevaSegment::Foot, Sex::Male, -1.0, 70.0),
                       doctest::Contains("height -1"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(segmentParameters(DeLevaSegment::Foot, Sex::Male, 1.7, 0.0),
                       doctest::Contains("mass 0"), std::invalid_argument);
  CHECK_THROWS_AS(segmentParameters(DeLevaSegment::Foot, Sex::Male, 1.7, 70.0, 0.0), std::invalid_argument);
}
