// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The drive as a Trajectory: legs (smoothed paths driven forward or in reverse, from rest to
// rest, with stops inside) turned into a table of the vehicle's state every 1 ms, and the body
// pitch and roll of a damped-spring suspension driven by the longitudinal and lateral
// acceleration. state_at() indexes the uniform table directly (O(1)) and interpolates with
// quintic Hermite polynomials in x, y, yaw, pitch and roll (C² across nodes), linearly in the
// rest; the reported derivatives are those of the tabulated motion, so they agree with finite
// differences of the pose to O(dt²).
//
// Attitude: R_world_base = Rz(yaw)·Ry(pitch)·Rx(roll) (REP-103 axes): pitch > 0 is nose down,
// as under braking; roll > 0 lifts the left side, as in a left turn (the body rolls outward).
// pitch_target = −pitch_gain·a_long, roll_target = roll_gain·a_lat (a_lat = v·yaw_rate);
// θ̈ = ω_n²(target − θ) − 2ζω_n·θ̇, integrated per node.
//
// Thread-safety: immutable after construction.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_DRIVE_TRAJECTORY_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_DRIVE_TRAJECTORY_H_

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "plugins/sources/garage_sim/sim/path_geometry.h"
#include "plugins/sources/garage_sim/sim/speed_profile.h"
#include "plugins/sources/garage_sim/sim/trajectory.h"

namespace avm::sim {

struct DriveLeg {
  SmoothPath path;
  int direction = 1;          // +1 forward, −1 reverse (the car's nose points against travel)
  std::vector<double> v_cap;  // [m/s] speed cap at s = i·path.ds (cruise and lateral limit)
  std::vector<std::pair<double, double>> stops;  // (s [m], duration [s]) strictly inside
  double hold_after_s = 0.0;                     // [s] standing still after the leg
  std::string kind = "drive";  // manoeuvre name of the leg ("drive", "reverse_park")
  std::vector<std::pair<double, double>> revisit_s;  // [m] s ranges marked "revisit"
};

struct DriveDynamics {
  SpeedLimits limits;
  double stand_still_s = 3.0;              // [s] at the start
  double wheelbase_m = 2.8;                // [m] for the virtual steering angle
  double pitch_gain = 0.8 * M_PI / 180.0;  // [rad/(m/s²)]
  double roll_gain = 0.6 * M_PI / 180.0;   // [rad/(m/s²)]
  double suspension_frequency_hz = 1.5;    // [Hz] natural frequency ω_n/2π
  double suspension_damping = 0.7;         // ζ
};

std::unique_ptr<Trajectory> build_drive(const std::vector<DriveLeg>& legs,
                                        const DriveDynamics& dynamics);

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_DRIVE_TRAJECTORY_H_
