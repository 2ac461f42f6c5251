// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The kernel's rig (rig.h) as the SDK's sdk::Rig, which the plugin registry hands to every
// instance it creates (avm_create_args::rig, API minor 3).
#ifndef AVM_FRAMEWORK_RIG_SDK_RIG_H_
#define AVM_FRAMEWORK_RIG_SDK_RIG_H_

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "avm/sdk/rig.h"
#include "framework/rig/rig.h"

namespace avm::rig {

avm_pose to_avm_pose(const Eigen::Isometry3d& T);
// The inverse of to_avm_pose; the quaternion is normalized.
Eigen::Isometry3d from_avm_pose(const avm_pose& pose);
sdk::Rig to_sdk_rig(const Rig& rig);

// The (x, y, rz) block of an SDK 6×6 row-major covariance (x, y, z, rx, ry, rz).
Eigen::Matrix3d planar_covariance(const avm_covariance& covariance);

}  // namespace avm::rig

#endif  // AVM_FRAMEWORK_RIG_SDK_RIG_H_
