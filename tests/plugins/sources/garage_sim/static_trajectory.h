// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// A Trajectory standing still at one pose for a given duration, for the IMU tests.
#ifndef AVM_TESTS_PLUGINS_SOURCES_GARAGE_SIM_STATIC_TRAJECTORY_H_
#define AVM_TESTS_PLUGINS_SOURCES_GARAGE_SIM_STATIC_TRAJECTORY_H_

#include <algorithm>
#include <vector>

#include "plugins/sources/garage_sim/sim/trajectory.h"

namespace avm::sim::testing {

class StaticTrajectory final : public Trajectory {
 public:
  StaticTrajectory(int64_t duration_ns, double x, double y, double yaw)
      : end_(duration_ns), x_(x), y_(y), yaw_(yaw) {}
  int64_t start_ns() const override { return 0; }
  int64_t end_ns() const override { return end_; }
  double path_length_m() const override { return 0.0; }
  const std::vector<Manoeuvre>& manoeuvres() const override { return manoeuvres_; }
  VehicleState state_at(int64_t stamp_ns) const override {
    VehicleState s;
    s.stamp_ns = std::clamp<int64_t>(stamp_ns, 0, end_);
    s.x = x_;
    s.y = y_;
    s.yaw = yaw_;
    s.T_world_base.linear() = Eigen::AngleAxisd(yaw_, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    s.T_world_base.translation() = Eigen::Vector3d(x_, y_, 0.0);
    return s;
  }

 private:
  int64_t end_;
  double x_, y_, yaw_;
  std::vector<Manoeuvre> manoeuvres_;
};

}  // namespace avm::sim::testing

#endif  // AVM_TESTS_PLUGINS_SOURCES_GARAGE_SIM_STATIC_TRAJECTORY_H_
