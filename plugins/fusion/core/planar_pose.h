// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// SE(2) helpers shared by the fusion modes: a planar pose (x, y, yaw) and the conversions to
// and from the ABI's SE(3) pose and 6×6 covariance (abi.h).
//
// Frames and perturbations: a Pose2 is T_a_b restricted to the plane (x, y [m] of b's origin in
// a, yaw [rad] of b's x axis in a). The modes propagate covariances of the ADDITIVE error in a
// (δx, δy in frame a, δyaw); the ABI's covariance is of the RIGHT perturbation
// T = T_hat·Exp(δ), δ = (ρ, φ) in b. To first order ρ = R(yaw)ᵀ·(p − p̂), φ = yaw − yaw_hat,
// so the two are related by J = blockdiag(R(yaw)ᵀ, 1): P_right = J·P_additive·Jᵀ.
//
// The 6×6 covariance (tangent order x, y, z, rx, ry, rz, row-major) carries the planar block in
// rows/columns (0, 1, 5); z, rx and ry, which a planar mode does not estimate, get the small
// fixed variances kFixedZVariance [m²] and kFixedTiltVariance [rad²] (1 cm, 0.57°: the BEV
// floor's flatness and the body's suspension tilt a planar consumer ignores), no correlation.
#ifndef AVM_PLUGINS_FUSION_CORE_PLANAR_POSE_H_
#define AVM_PLUGINS_FUSION_CORE_PLANAR_POSE_H_

#include <Eigen/Core>
#include <cmath>

#include "avm/sdk/abi.h"

namespace avm::fusion {

inline constexpr double kFixedZVariance = 1e-4;     // [m²]
inline constexpr double kFixedTiltVariance = 1e-4;  // [rad²]

struct Pose2 {
  double x = 0.0;    // [m]
  double y = 0.0;    // [m]
  double yaw = 0.0;  // [rad]
};

inline double wrap_angle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// a ∘ b: b expressed in a's frame composed onto a.
inline Pose2 compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, a.yaw + b.yaw};
}

// a⁻¹ ∘ b: b relative to a, in a's frame.
inline Pose2 between(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  const double dx = b.x - a.x, dy = b.y - a.y;
  return {c * dx + s * dy, -s * dx + c * dy, wrap_angle(b.yaw - a.yaw)};
}

// P_right = J·P_additive·Jᵀ with J = blockdiag(R(yaw)ᵀ, 1), and its inverse.
inline Eigen::Matrix3d additive_to_right(const Eigen::Matrix3d& P, double yaw) {
  Eigen::Matrix3d J = Eigen::Matrix3d::Identity();
  J.topLeftCorner<2, 2>() << std::cos(yaw), std::sin(yaw), -std::sin(yaw), std::cos(yaw);
  return J * P * J.transpose();
}
inline Eigen::Matrix3d right_to_additive(const Eigen::Matrix3d& P, double yaw) {
  return additive_to_right(P, -yaw);
}

// The additive covariance of a ∘ d (in a's parent frame) for independent errors of a (additive,
// parent frame) and d (additive, a's frame):
//   J_a = [[1, 0, −(R_a·p_d)_y], [0, 1, (R_a·p_d)_x], [0, 0, 1]],  J_d = blockdiag(R_a, 1).
Eigen::Matrix3d compose_covariance(const Pose2& a, const Eigen::Matrix3d& P_a, const Pose2& d,
                                   const Eigen::Matrix3d& P_d);

// The ABI pose of a planar pose; roll and pitch [rad] optional (R = Rz(yaw)·Ry(pitch)·Rx(roll)).
avm_pose to_avm_pose(const Pose2& p, double roll = 0.0, double pitch = 0.0);
// The planar part of an ABI pose (yaw of the rotated x axis projected on the floor); throws
// sdk::Error(INVALID_ARGUMENT) naming `what` when it holds a non-finite value or a quaternion
// whose norm is not 1 ± 1e-6.
Pose2 from_avm_pose(const avm_pose& pose, const char* what);

// The 6×6 ABI covariance from a planar right-perturbation block (x, y, yaw) and fixed z, rx, ry
// variances.
avm_covariance to_avm_covariance(const Eigen::Matrix3d& P_right,
                                 double z_variance = kFixedZVariance,
                                 double tilt_variance = kFixedTiltVariance);
// Rows/columns (0, 1, 5) of an ABI covariance; throws naming `what` when that block is not
// finite, symmetric (1e-9 relative) or positive definite.
Eigen::Matrix3d planar_block(const avm_covariance& covariance, const char* what);

}  // namespace avm::fusion

#endif  // AVM_PLUGINS_FUSION_CORE_PLANAR_POSE_H_
