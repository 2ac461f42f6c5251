// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Speed along one leg of the drive, from rest to rest: the fastest profile under a per-sample
// speed cap (cruise speed, lateral-acceleration limit v ≤ √(a_lat/|κ|)), the acceleration and
// deceleration limits (forward–backward passes in v²(s)), turned into time at step dt, then
// smoothed by two box filters of `smoothing_s` in time. Box filters keep the leg's length
// (∫v dt, exact with zero padding and a final rescale of < 1e-3), never raise |v| or |dv/dt|
// above the unfiltered maxima, and make the acceleration continuous (jerk bounded by
// max_accel / smoothing_s): the position is C² as the Trajectory contract asks.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_SPEED_PROFILE_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_SPEED_PROFILE_H_

#include <vector>

namespace avm::sim {

struct SpeedLimits {
  double max_accel_mps2 = 1.0;  // [m/s²]
  double max_decel_mps2 = 1.5;  // [m/s²] (positive)
  double smoothing_s = 0.4;     // [s] width of each of the two box filters
};

struct LegProfile {
  std::vector<double> s;  // [m] arc length at t = k·dt, from 0 to the leg's length
  std::vector<double> v;  // [m/s] ≥ 0, 0 at both ends
  std::vector<double> a;  // [m/s²] dv/dt (central differences)
};

// v_cap: the speed cap at arc lengths i·ds, i = 0..n−1, with (n−1)·ds == length.
LegProfile plan_leg_profile(const std::vector<double>& v_cap, double ds, const SpeedLimits& limits,
                            double dt);

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_SPEED_PROFILE_H_
