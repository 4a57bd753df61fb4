// How much of the body's weight each contact bears over the cycle: the clinical reading of partial weight
// bearing (peak and mean load of the injured foot in its stance, and its share of what the ground carries),
// for every foot and crutch of a result.
#pragma once

#include <string>
#include <vector>

#include "crutchgait/gait/result.hpp"

namespace crutchgait::gait {

struct ContactBearing {
  std::string contact;          ///< foot_r, crutch_l, ...
  ContactRole role;             ///< injured, healthy, crutch
  double peak_bw = 0.0;         ///< largest vertical force [body weights]
  double mean_stance_bw = 0.0;  ///< mean vertical force while in stance [body weights] (0 without stance)
  double stance_percent = 0.0;  ///< share of the cycle in stance [%]
  double impulse_bw_s = 0.0;    ///< vertical impulse over the cycle [body weights x s]
  double impulse_share = 0.0;   ///< its share of all contacts' vertical impulse (0..1)
};

/// Per contact of `result`, in its order; a contact is in stance where its vertical force exceeds
/// `stance_load_bw` body weights (the physics checks' stance threshold). Integrals by the trapezoid rule over
/// the written samples.
std::vector<ContactBearing> weightBearing(const GaitResult& result, double stance_load_bw = 0.05);

}  // namespace crutchgait::gait
