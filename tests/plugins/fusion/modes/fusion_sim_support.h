// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Test support for the fusion modes: the garage simulator's car as an sdk::Rig, simulated IMU
// and wheel streams merged in stamp order (IMU first at equal stamps, as a time-ordered source
// delivers them), planar truth, and NEES.
#ifndef AVM_TESTS_PLUGINS_FUSION_MODES_FUSION_SIM_SUPPORT_H_
#define AVM_TESTS_PLUGINS_FUSION_MODES_FUSION_SIM_SUPPORT_H_

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>

#include "avm/sdk/abi.h"
#include "avm/sdk/rig.h"
#include "plugins/fusion/core/planar_pose.h"
#include "plugins/sources/garage_sim/sim/imu_simulator.h"
#include "plugins/sources/garage_sim/sim/wheel_simulator.h"

namespace avm::fusion::testing {

// A rotated, offset IMU (exercises T_base_imu).
inline Eigen::Isometry3d sim_T_base_imu() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(1.5, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(1.4, 0.2, 0.5);
  return T;
}

// The simulator's nominal car (WheelGeometry defaults) with that IMU.
inline sdk::Rig sim_rig(bool imu = true, bool wheels = true) {
  sdk::Rig rig;
  rig.name = "fusion_test_car";
  if (imu) {
    const Eigen::Isometry3d T = sim_T_base_imu();
    const Eigen::Quaterniond q(T.linear());
    sdk::RigImu i;
    i.T_base_imu = avm_pose{{T.translation().x(), T.translation().y(), T.translation().z()},
                            {q.x(), q.y(), q.z(), q.w()}};
    rig.imu = i;
  }
  if (wheels) {
    const sim::WheelGeometry g;
    sdk::RigWheels w;
    w.radii_m = g.radii_m;
    w.ticks_per_revolution = g.ticks_per_revolution;
    w.front_track_m = g.front_track_m;
    w.rear_track_m = g.rear_track_m;
    w.wheelbase_m = g.wheelbase_m;
    rig.wheels = w;
  }
  return rig;
}

// Streams the drive's IMU and wheel samples up to end_ns in stamp order (IMU first at equal
// stamps) into the callbacks; `at` is called at each stamp once everything up to it was given.
inline void stream_drive(const sim::Trajectory& drive, const sim::ImuParams& imu_params,
                         const sim::WheelParams& wheel_params, uint64_t seed, int64_t end_ns,
                         const std::function<void(const avm_imu_sample&)>& on_imu,
                         const std::function<void(const avm_wheel_sample&)>& on_wheels) {
  sim::ImuSimulator imu(drive, sim_T_base_imu(), imu_params, seed);
  sim::WheelSimulator wheels(drive, sim::WheelGeometry{}, wheel_params, seed);
  avm_imu_sample i{};
  avm_wheel_sample w{};
  bool has_i = imu.next(&i), has_w = wheels.next(&w);
  while ((has_i && i.stamp_ns <= end_ns) || (has_w && w.stamp_ns <= end_ns)) {
    const bool take_imu = has_i && i.stamp_ns <= end_ns &&
                          (!has_w || w.stamp_ns > end_ns || i.stamp_ns <= w.stamp_ns);
    if (take_imu) {
      on_imu(i);
      has_i = imu.next(&i);
    } else {
      on_wheels(w);
      has_w = wheels.next(&w);
    }
  }
}

inline Pose2 planar_truth(const sim::Trajectory& drive, int64_t t) {
  const sim::VehicleState s = drive.state_at(t);
  return {s.x, s.y, s.yaw};
}

// NEES of the right-perturbation error between an estimate and the truth, planar (x, y, yaw).
inline double planar_nees(const Pose2& estimate, const Pose2& truth, const Eigen::Matrix3d& P) {
  const Pose2 d = between(estimate, truth);
  const Eigen::Vector3d e(d.x, d.y, d.yaw);
  return e.dot(P.ldlt().solve(e));
}

inline double rotation_nees(const Eigen::Matrix3d& estimate, const Eigen::Matrix3d& truth,
                            const Eigen::Matrix3d& P) {
  const Eigen::AngleAxisd aa(estimate.transpose() * truth);
  const Eigen::Vector3d e = aa.angle() * aa.axis();
  return e.dot(P.ldlt().solve(e));
}

inline Eigen::Matrix3d rotation_of(const avm_pose& p) {
  const double* q = p.rotation_xyzw;
  return Eigen::Quaterniond(q[3], q[0], q[1], q[2]).toRotationMatrix();
}

inline Eigen::Matrix3d rotation_block(const avm_covariance& c) {
  Eigen::Matrix3d P;
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) {
      P(r, k) = c.m[(3 + r) * 6 + 3 + k];
    }
  }
  return P;
}

}  // namespace avm::fusion::testing

#endif  // AVM_TESTS_PLUGINS_FUSION_MODES_FUSION_SIM_SUPPORT_H_
