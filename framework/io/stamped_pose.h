// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#pragma once

#include <Eigen/Geometry>
#include <cstdint>

namespace avm::io {

// A pose at a time stamp, as stored in trajectory files (TUM) and compared by framework/eval.
//
// The pose is T_ref_body: it maps coordinates in the body frame (base_link for the kernel's
// output, whatever the ground truth describes for a dataset) into the trajectory's reference
// frame (map, odom, or the ground-truth world). It is kept as translation + unit quaternion,
// exactly as a file holds it, so that write -> read returns bit-identical values; converting to
// a matrix and back would re-derive the quaternion and change its last bits.
struct StampedPose {
  // Time stamp [ns] (DESIGN.md §5: int64 nanoseconds).
  std::int64_t stamp_ns = 0;
  // Translation of T_ref_body [m].
  Eigen::Vector3d p_ref_body = Eigen::Vector3d::Zero();
  // Rotation of T_ref_body, unit norm. Sign is kept as given (q and -q are the same rotation).
  Eigen::Quaterniond q_ref_body = Eigen::Quaterniond::Identity();

  // The pose as a rigid transform (rotation from the quaternion, which must be unit).
  Eigen::Isometry3d T_ref_body() const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = q_ref_body.toRotationMatrix();
    T.translation() = p_ref_body;
    return T;
  }

  // Builds a stamped pose from a rigid transform; the rotation part must be orthonormal.
  static StampedPose from_isometry(std::int64_t stamp_ns, const Eigen::Isometry3d& T_ref_body) {
    StampedPose pose;
    pose.stamp_ns = stamp_ns;
    pose.p_ref_body = T_ref_body.translation();
    pose.q_ref_body = Eigen::Quaterniond(T_ref_body.rotation()).normalized();
    return pose;
  }
};

}  // namespace avm::io
