// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/rig/rig_pose.h"

#include <cmath>
#include <cstdio>

#include "avm/sdk/params.h"

namespace avm::rig {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

Eigen::Matrix4d matrix_of(const std::vector<double>& row_major) {
  return Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(row_major.data());
}

std::string format(double v) { return sdk::ParamValue::format_double(v); }

}  // namespace

Eigen::Matrix3d rotation_from_rpy_deg(const Eigen::Vector3d& rpy_deg) {
  const Eigen::Vector3d rpy = rpy_deg * kDegToRad;
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Isometry3d pose_from_translation_rpy_deg(const Eigen::Vector3d& translation,
                                                const Eigen::Vector3d& rpy_deg) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rotation_from_rpy_deg(rpy_deg);
  T.translation() = translation;
  return T;
}

std::string check_rigid_matrix(const std::vector<double>& row_major, double tolerance) {
  if (row_major.size() != 16) {
    return "expected 16 values, got " + std::to_string(row_major.size());
  }
  const Eigen::Matrix4d M = matrix_of(row_major);
  if (M.row(3) != Eigen::RowVector4d(0.0, 0.0, 0.0, 1.0)) {
    return "bottom row must be [0, 0, 0, 1], got [" + format(M(3, 0)) + ", " + format(M(3, 1)) +
           ", " + format(M(3, 2)) + ", " + format(M(3, 3)) + "]";
  }
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  const double error = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(error <= tolerance)) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "rotation is not orthonormal (max |R^T R - I| = %.3g > %.3g)",
                  error, tolerance);
    return buf;
  }
  if (R.determinant() < 0.0) {
    return "rotation has determinant -1 (a reflection, not a rotation)";
  }
  return "";
}

Eigen::Isometry3d pose_from_matrix(const std::vector<double>& row_major) {
  Eigen::Isometry3d T;
  T.matrix() = matrix_of(row_major);
  return T;
}

}  // namespace avm::rig
