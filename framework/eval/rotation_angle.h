// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#pragma once

#include <Eigen/Geometry>
#include <cmath>

namespace avm::eval {

inline constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

// Angle of the rotation R (geodesic distance to the identity) [rad], in [0, pi]. Computed from
// the quaternion (2 atan2(|v|, |w|)), accurate also for small angles where acos((tr R - 1) / 2)
// loses half the digits.
inline double rotation_angle(const Eigen::Matrix3d& R) { return Eigen::AngleAxisd(R).angle(); }

// yaw of R: the rotation about z of its x axis projected on the x-y plane,
// atan2(R(1,0), R(0,0)) [rad], in (-pi, pi]. Equals the rotation angle for rotations about z.
inline double yaw(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

}  // namespace avm::eval
