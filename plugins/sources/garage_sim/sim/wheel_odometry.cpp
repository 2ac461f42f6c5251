// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/wheel_odometry.h"

#include <algorithm>
#include <cmath>

namespace avm::sim {
namespace {

Eigen::Vector2d relative_translation(const PlanarPose& a, const PlanarPose& b) {
  const Eigen::Vector2d d(b.x - a.x, b.y - a.y);
  return Eigen::Rotation2Dd(-a.yaw) * d;
}

PlanarPose truth_pose(const Trajectory& t, int64_t stamp) {
  const VehicleState s = t.state_at(stamp);
  return {stamp, s.x, s.y, s.yaw};
}

}  // namespace

std::vector<PlanarPose> integrate_wheel_odometry(const std::vector<avm_wheel_sample>& samples,
                                                 const WheelGeometry& g, const PlanarPose& start) {
  std::vector<PlanarPose> out;
  out.reserve(samples.size());
  PlanarPose p = start;
  const double k = 2.0 * M_PI / static_cast<double>(g.ticks_per_revolution);
  for (size_t i = 0; i < samples.size(); ++i) {
    if (i > 0) {
      const double dl =
          static_cast<double>(samples[i].ticks[2] - samples[i - 1].ticks[2]) * k * g.radii_m[2];
      const double dr =
          static_cast<double>(samples[i].ticks[3] - samples[i - 1].ticks[3]) * k * g.radii_m[3];
      const double ds = 0.5 * (dl + dr);
      const double dyaw = (dr - dl) / g.rear_track_m;
      p.x += ds * std::cos(p.yaw + 0.5 * dyaw);
      p.y += ds * std::sin(p.yaw + 0.5 * dyaw);
      p.yaw += dyaw;
    }
    p.stamp_ns = samples[i].stamp_ns;
    out.push_back(p);
  }
  return out;
}

PlanarPose pose_at(const std::vector<PlanarPose>& poses, int64_t stamp) {
  if (stamp <= poses.front().stamp_ns) {
    return poses.front();
  }
  if (stamp >= poses.back().stamp_ns) {
    return poses.back();
  }
  const auto it = std::upper_bound(poses.begin(), poses.end(), stamp,
                                   [](int64_t t, const PlanarPose& p) { return t < p.stamp_ns; });
  const PlanarPose& b = *it;
  const PlanarPose& a = *(it - 1);
  const double u =
      static_cast<double>(stamp - a.stamp_ns) / static_cast<double>(b.stamp_ns - a.stamp_ns);
  return {stamp, a.x + u * (b.x - a.x), a.y + u * (b.y - a.y), a.yaw + u * (b.yaw - a.yaw)};
}

std::vector<double> drift_at_revisits(const std::vector<PlanarPose>& odo, const Trajectory& truth,
                                      const std::vector<RevisitPair>& revisits) {
  std::vector<double> out;
  out.reserve(revisits.size());
  for (const RevisitPair& r : revisits) {
    const Eigen::Vector2d d_odo =
        relative_translation(pose_at(odo, r.stamp_a_ns), pose_at(odo, r.stamp_b_ns));
    const Eigen::Vector2d d_true =
        relative_translation(truth_pose(truth, r.stamp_a_ns), truth_pose(truth, r.stamp_b_ns));
    out.push_back((d_odo - d_true).norm());
  }
  return out;
}

std::vector<double> drift_at_revisit_events(const std::vector<PlanarPose>& odometry,
                                            const Trajectory& truth,
                                            const std::vector<RevisitPair>& revisits,
                                            double gap_s) {
  std::vector<RevisitPair> firsts;
  for (size_t i = 0; i < revisits.size(); ++i) {
    if (i == 0 ||
        static_cast<double>(revisits[i].stamp_b_ns - revisits[i - 1].stamp_b_ns) * 1e-9 > gap_s) {
      firsts.push_back(revisits[i]);
    }
  }
  return drift_at_revisits(odometry, truth, firsts);
}

}  // namespace avm::sim
