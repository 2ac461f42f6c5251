// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Wheel-only dead reckoning of the simulated encoders: the documented yardstick of how hard
// the drive is. Uses the rig's NOMINAL rear radii and rear track (what a pipeline without
// calibration knows): per sample, d_l, d_r = Δticks·2π·r/tpr of the rear wheels,
//   ds = (d_l + d_r)/2,  dyaw = (d_r − d_l)/t_r,  x += ds·cos(yaw + dyaw/2), y += ds·sin(…),
//   yaw += dyaw   (midpoint integration).
// drift_at_revisits: for each revisit pair (a, b) the position error of the odometry's
// relative motion T_a⁻¹·T_b against the truth's over the same interval [m].
// drift_at_revisit_events: the same at the first pair of each revisit event (runs of pairs
// whose later stamps are < gap_s apart, revisits.h): the drift accumulated by the time the
// revisit opportunity opens. (Along one event the per-pair value varies, and where the two
// passes run in opposite directions it can cross zero by coincidence.) Plain functions.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_WHEEL_ODOMETRY_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_WHEEL_ODOMETRY_H_

#include <cstdint>
#include <vector>

#include "avm/sdk/abi.h"
#include "plugins/sources/garage_sim/sim/revisits.h"
#include "plugins/sources/garage_sim/sim/trajectory.h"
#include "plugins/sources/garage_sim/sim/wheel_simulator.h"

namespace avm::sim {

struct PlanarPose {
  int64_t stamp_ns = 0;
  double x = 0.0, y = 0.0, yaw = 0.0;  // [m], [rad]
};

// One pose per wheel sample, starting at `start` (its stamp is ignored).
std::vector<PlanarPose> integrate_wheel_odometry(const std::vector<avm_wheel_sample>& samples,
                                                 const WheelGeometry& nominal,
                                                 const PlanarPose& start);

// Linear interpolation (yaw unwrapped) at stamp, clamped to the poses' span.
PlanarPose pose_at(const std::vector<PlanarPose>& poses, int64_t stamp_ns);

std::vector<double> drift_at_revisits(const std::vector<PlanarPose>& odometry,
                                      const Trajectory& truth,
                                      const std::vector<RevisitPair>& revisits);

std::vector<double> drift_at_revisit_events(const std::vector<PlanarPose>& odometry,
                                            const Trajectory& truth,
                                            const std::vector<RevisitPair>& revisits,
                                            double gap_s = 5.0);

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_WHEEL_ODOMETRY_H_
