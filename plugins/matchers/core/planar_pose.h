// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// SE(2) poses for the planar matchers (DESIGN.md §5: estimation is SE(2); points lie on the
// floor). A Pose2 T_a_b = (x, y, yaw) maps a point p_b of frame b into frame a:
//   p_a = R(yaw) · p_b + (x, y),   R(yaw) = [[cos, -sin], [sin, cos]]   [m, rad]
// Perturbations are on the right, in b's coordinates, tangent order (x, y, rz) as in the 6x6
// covariances of abi.h (x, y, z, rx, ry, rz):
//   T ⊞ δ = (t + R(yaw) · (δx, δy), yaw + δθ)
// which agrees with T · Exp(δ) to first order (the matchers' covariances are first-order), and
// keeps the update of t along a direction exactly R · (δx, δy): "no update along a degenerate
// direction" then holds exactly for the translation (semantic_icp.h, solution remapping).
// The error of an estimate against the truth in the same chart: δ = truth ⊟ estimate with
//   δ = (R(yaw_est)ᵀ · (t_true − t_est), wrap(yaw_true − yaw_est)).
#ifndef AVM_PLUGINS_MATCHERS_CORE_PLANAR_POSE_H_
#define AVM_PLUGINS_MATCHERS_CORE_PLANAR_POSE_H_

#include <Eigen/Core>
#include <cmath>

#include "avm/sdk/abi.h"

namespace avm::matchers {

inline double wrap_angle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

struct Pose2 {
  double x = 0.0;    // [m]
  double y = 0.0;    // [m]
  double yaw = 0.0;  // [rad]

  Eigen::Matrix2d rotation() const {
    const double c = std::cos(yaw);
    const double s = std::sin(yaw);
    Eigen::Matrix2d R;
    R << c, -s, s, c;
    return R;
  }
  Eigen::Vector2d translation() const { return {x, y}; }
  Eigen::Vector2d apply(const Eigen::Vector2d& p) const { return rotation() * p + translation(); }
  Pose2 inverse() const {
    const Eigen::Vector2d t = -(rotation().transpose() * translation());
    return {t.x(), t.y(), -yaw};
  }
  // T ⊞ δ, δ = (δx, δy, δθ) in this pose's (the child frame's) coordinates.
  Pose2 retract(const Eigen::Vector3d& delta) const {
    const Eigen::Vector2d t = translation() + rotation() * delta.head<2>();
    return {t.x(), t.y(), wrap_angle(yaw + delta.z())};
  }
  // `other` ⊟ this: the δ with this ⊞ δ = other.
  Eigen::Vector3d local(const Pose2& other) const {
    const Eigen::Vector2d d = rotation().transpose() * (other.translation() - translation());
    return {d.x(), d.y(), wrap_angle(other.yaw - yaw)};
  }
  bool finite() const { return std::isfinite(x) && std::isfinite(y) && std::isfinite(yaw); }
};

inline Pose2 compose(const Pose2& a, const Pose2& b) {
  const Eigen::Vector2d t = a.apply(b.translation());
  return {t.x(), t.y(), wrap_angle(a.yaw + b.yaw)};
}

// The planar part of an SE(3) pose: (x, y) and the yaw of its rotation (roll and pitch, which
// floor points do not observe, are dropped). Returns false when a value is not finite or the
// quaternion's norm is not within 1e-3 of 1.
inline bool planar_of(const avm_pose& pose, Pose2* out) {
  const double* q = pose.rotation_xyzw;
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(pose.translation[i])) {
      return false;
    }
  }
  double norm2 = 0.0;
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(q[i])) {
      return false;
    }
    norm2 += q[i] * q[i];
  }
  if (std::fabs(std::sqrt(norm2) - 1.0) > 1e-3) {
    return false;
  }
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  out->x = pose.translation[0];
  out->y = pose.translation[1];
  out->yaw = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  return true;
}

// A pure-yaw SE(3) pose at height z.
inline avm_pose to_avm_pose(const Pose2& T, double z) {
  avm_pose p{};
  p.translation[0] = T.x;
  p.translation[1] = T.y;
  p.translation[2] = z;
  p.rotation_xyzw[0] = 0.0;
  p.rotation_xyzw[1] = 0.0;
  p.rotation_xyzw[2] = std::sin(0.5 * T.yaw);
  p.rotation_xyzw[3] = std::cos(0.5 * T.yaw);
  return p;
}

}  // namespace avm::matchers

#endif  // AVM_PLUGINS_MATCHERS_CORE_PLANAR_POSE_H_
