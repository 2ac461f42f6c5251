// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/rig/bev_homography.h"

#include <gtest/gtest.h>

#include <vector>

#include "framework/rig/rig_pose.h"

namespace avm::rig {
namespace {

// The four cameras of configs/rigs/sim_garage.yaml, and an undistorted image of 1280×960.
std::vector<Eigen::Isometry3d> sim_garage_cameras() {
  return {pose_from_translation_rpy_deg({3.7, 0.0, 0.8}, {-125.0, 0.0, -90.0}),
          pose_from_translation_rpy_deg({2.0, 1.0, 1.0}, {-135.0, 0.0, 0.0}),
          pose_from_translation_rpy_deg({-1.0, 0.0, 0.9}, {-125.0, 0.0, 90.0}),
          pose_from_translation_rpy_deg({2.0, -1.0, 1.0}, {-135.0, 0.0, 180.0})};
}

Eigen::Matrix3d undistorted_K() {
  Eigen::Matrix3d K;
  K << 250.0, 0.0, 490.0, 0.0, 260.0, 380.0, 0.0, 0.0, 1.0;
  return K;
}

TEST(BevHomography, MapsFloorPointsSeenInTheUndistortedImageToTheirBevPixel) {
  const BevGeometry bev;
  const Eigen::Matrix3d K = undistorted_K();
  for (const Eigen::Isometry3d& T_base_cam : sim_garage_cameras()) {
    const Eigen::Matrix3d H = homography_from_extrinsics(T_base_cam, K, bev);
    for (const Eigen::Vector2d xy : {Eigen::Vector2d(4.5, 0.3), Eigen::Vector2d(2.1, 2.5),
                                     Eigen::Vector2d(-2.0, -0.4), Eigen::Vector2d(1.5, -2.6)}) {
      const Eigen::Vector3d p_cam = T_base_cam.inverse() * Eigen::Vector3d(xy.x(), xy.y(), 0.0);
      if (p_cam.z() <= 0.0) continue;  // behind this camera
      const Eigen::Vector3d p_u = K * p_cam;
      const Eigen::Vector3d p_bev = H * p_u;
      EXPECT_LT((p_bev.hnormalized() - bev.pixel_from_base(xy)).norm(), 1e-9);
    }
  }
}

// Eq. 1 ↔ extrinsics: T → H → T and H → T → H reproduce their input.
TEST(BevHomography, ExtrinsicsAndHomographyRoundTrip) {
  const BevGeometry bev;
  const Eigen::Matrix3d K = undistorted_K();
  for (const Eigen::Isometry3d& T_base_cam : sim_garage_cameras()) {
    const Eigen::Matrix3d H = homography_from_extrinsics(T_base_cam, K, bev);
    const ExtrinsicsFromHomography back = extrinsics_from_homography(H, K, bev);
    // Measured over the four cameras: ≤ 3.6e-15 m, ≤ 7.1e-16 in the rotation matrix.
    EXPECT_LT((back.T_base_cam.translation() - T_base_cam.translation()).norm(), 1e-9);
    EXPECT_LT((back.T_base_cam.linear() - T_base_cam.linear()).norm(), 1e-9);
    EXPECT_LT(back.column_norm_mismatch, 1e-9);
    EXPECT_LT(back.column_orthogonality, 1e-9);
    const Eigen::Matrix3d H2 = homography_from_extrinsics(back.T_base_cam, K, bev);
    EXPECT_LT((H2 - H).norm() / H.norm(), 1e-9);
  }
}

TEST(BevHomography, ANoisyHomographyGivesTheNearestRigidPoseAndSaysHowFarItWas) {
  const BevGeometry bev;
  const Eigen::Matrix3d K = undistorted_K();
  const Eigen::Isometry3d T_base_cam = sim_garage_cameras()[0];
  Eigen::Matrix3d H = homography_from_extrinsics(T_base_cam, K, bev);
  H(0, 0) *= 1.001;  // a 0.1 % error in one entry
  const ExtrinsicsFromHomography back = extrinsics_from_homography(H, K, bev);
  EXPECT_GT(back.column_norm_mismatch + back.column_orthogonality, 1e-5);
  EXPECT_NEAR(back.T_base_cam.linear().determinant(), 1.0, 1e-12);
  EXPECT_LT((back.T_base_cam.translation() - T_base_cam.translation()).norm(), 0.05);
}

TEST(BevHomography, RefusesASingularHomography) {
  EXPECT_THROW(extrinsics_from_homography(Eigen::Matrix3d::Zero(), undistorted_K(), BevGeometry{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace avm::rig
