// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/rig/sdk_rig.h"

namespace avm::rig {

avm_pose to_avm_pose(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.rotation());
  const Eigen::Vector3d t = T.translation();
  return avm_pose{{t.x(), t.y(), t.z()}, {q.x(), q.y(), q.z(), q.w()}};
}

Eigen::Isometry3d from_avm_pose(const avm_pose& pose) {
  const double* q = pose.rotation_xyzw;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(pose.translation[0], pose.translation[1], pose.translation[2]);
  return T;
}

Eigen::Matrix3d planar_covariance(const avm_covariance& covariance) {
  constexpr int kIndex[3] = {0, 1, 5};
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out(r, c) = covariance.m[kIndex[r] * 6 + kIndex[c]];
  }
  return out;
}

sdk::Rig to_sdk_rig(const Rig& rig) {
  sdk::Rig out;
  out.name = rig.name;
  for (const Camera& c : rig.cameras) {
    sdk::RigCamera camera;
    camera.name = c.name;
    camera.model = c.model;
    camera.model_params = c.params;
    camera.width = c.width;
    camera.height = c.height;
    camera.T_base_cam = to_avm_pose(c.T_base_cam);
    camera.time_offset_s = c.time_offset_s;
    out.cameras.push_back(std::move(camera));
  }
  out.bev.width_px = rig.bev.width_px;
  out.bev.height_px = rig.bev.height_px;
  out.bev.metres_per_pixel = rig.bev.metres_per_pixel;
  out.bev.base_link_px = {rig.bev.base_link_px.x(), rig.bev.base_link_px.y()};
  if (rig.imu) {
    out.imu = sdk::RigImu{to_avm_pose(rig.imu->T_base_imu), rig.imu->time_offset_s};
  }
  if (rig.wheels) {
    sdk::RigWheels w;
    w.radii_m = rig.wheels->radii_m;
    w.ticks_per_revolution = rig.wheels->ticks_per_revolution;
    w.front_track_m = rig.wheels->front_track_m;
    w.rear_track_m = rig.wheels->rear_track_m;
    w.wheelbase_m = rig.wheels->wheelbase_m;
    w.time_offset_s = rig.wheels->time_offset_s;
    out.wheels = w;
  }
  return out;
}

}  // namespace avm::rig
