// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Rigid transforms as a rig file writes them: {translation: [x, y, z], rpy_deg: [r, p, y]}
// or {matrix: 4x4 row-major}.
//
// rpy_deg are fixed-axis roll, pitch, yaw in degrees (ROS/URDF): R = Rz(yaw) Ry(pitch) Rx(roll).
// T_a_b maps coordinates in frame b into frame a.
#ifndef AVM_FRAMEWORK_RIG_RIG_POSE_H_
#define AVM_FRAMEWORK_RIG_RIG_POSE_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace avm::rig {

Eigen::Matrix3d rotation_from_rpy_deg(const Eigen::Vector3d& rpy_deg);
Eigen::Isometry3d pose_from_translation_rpy_deg(const Eigen::Vector3d& translation,
                                                const Eigen::Vector3d& rpy_deg);

// "" when the 16 row-major values form a rigid transform: a rotation block with
// |RᵀR - I| (max abs entry) <= tolerance and det(R) > 0, and a bottom row 0 0 0 1; otherwise
// what is wrong, e.g. "rotation is not orthonormal (max |RᵀR - I| = 0.02 > 1e-06)".
std::string check_rigid_matrix(const std::vector<double>& row_major, double tolerance = 1e-6);
// The transform of 16 row-major values (which check_rigid_matrix accepted).
Eigen::Isometry3d pose_from_matrix(const std::vector<double>& row_major);

}  // namespace avm::rig

#endif  // AVM_FRAMEWORK_RIG_RIG_POSE_H_
