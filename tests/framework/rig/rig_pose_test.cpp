// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/rig/rig_pose.h"

#include <gtest/gtest.h>

#include <cmath>

namespace avm::rig {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

void expect_near(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  EXPECT_NEAR((a - b).norm(), 0.0, 1e-12) << a.transpose() << " vs " << b.transpose();
}

TEST(RigPose, RollPitchYawAreFixedAxisZyx) {
  expect_near(rotation_from_rpy_deg({0, 0, 90}) * Eigen::Vector3d::UnitX(),
              Eigen::Vector3d::UnitY());
  expect_near(rotation_from_rpy_deg({0, 90, 0}) * Eigen::Vector3d::UnitX(),
              -Eigen::Vector3d::UnitZ());
  expect_near(rotation_from_rpy_deg({90, 0, 0}) * Eigen::Vector3d::UnitY(),
              Eigen::Vector3d::UnitZ());
  // Roll first, then pitch, then yaw, all about the fixed axes.
  const Eigen::Matrix3d R = rotation_from_rpy_deg({10, 20, 30});
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(30 * kDeg, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(20 * kDeg, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(10 * kDeg, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_NEAR((R - expected).norm(), 0.0, 1e-12);
}

// docs/rig.md: a camera heading psi pitched down by theta has rpy_deg [-90 - theta, 0, psi - 90].
TEST(RigPose, TheDocumentedCameraFormulaPointsTheOpticalAxis) {
  for (const double psi : {0.0, 90.0, 180.0, -90.0, 30.0}) {
    for (const double theta : {0.0, 35.0, 45.0}) {
      const Eigen::Matrix3d R = rotation_from_rpy_deg({-90 - theta, 0, psi - 90});
      const double c = std::cos(theta * kDeg);
      expect_near(R.col(2), {c * std::cos(psi * kDeg), c * std::sin(psi * kDeg),
                             -std::sin(theta * kDeg)});                           // z: the axis
      expect_near(R.col(0), {std::sin(psi * kDeg), -std::cos(psi * kDeg), 0.0});  // x: right
    }
  }
}

TEST(RigPose, BuildsPoses) {
  const Eigen::Isometry3d T = pose_from_translation_rpy_deg({1, 2, 3}, {0, 0, 90});
  expect_near(T * Eigen::Vector3d(1, 0, 0), {1, 3, 3});
  const Eigen::Isometry3d M = pose_from_matrix({0, -1, 0, 1, 1, 0, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1});
  EXPECT_NEAR((M.matrix() - T.matrix()).norm(), 0.0, 1e-12);
}

TEST(RigPose, ChecksRigidMatrices) {
  EXPECT_EQ(check_rigid_matrix({1, 0, 0, 5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}), "");
  const Eigen::Matrix3d R = rotation_from_rpy_deg({-125, 0, -90});
  std::vector<double> m;
  for (int r = 0; r < 3; ++r) {
    m.insert(m.end(), {R(r, 0), R(r, 1), R(r, 2), 0.0});
  }
  m.insert(m.end(), {0, 0, 0, 1});
  EXPECT_EQ(check_rigid_matrix(m), "");
  EXPECT_EQ(check_rigid_matrix({1, 0.1, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}),
            "rotation is not orthonormal (max |R^T R - I| = 0.1 > 1e-06)");
  EXPECT_EQ(check_rigid_matrix({-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}),
            "rotation has determinant -1 (a reflection, not a rotation)");
  EXPECT_EQ(check_rigid_matrix({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0.5, 1}),
            "bottom row must be [0, 0, 0, 1], got [0, 0, 0.5, 1]");
  EXPECT_EQ(check_rigid_matrix({1, 0, 0}), "expected 16 values, got 3");
  EXPECT_EQ(check_rigid_matrix({1, 0.001, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, 0.01), "");
}

}  // namespace
}  // namespace avm::rig
