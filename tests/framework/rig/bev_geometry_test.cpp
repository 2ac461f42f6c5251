// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/rig/bev_geometry.h"

#include <gtest/gtest.h>

namespace avm::rig {
namespace {

constexpr double kM = 0.010524;  // DESIGN §5

void expect_near(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  EXPECT_NEAR(a.x(), b.x(), 1e-9);
  EXPECT_NEAR(a.y(), b.y(), 1e-9);
}

TEST(BevGeometry, DefaultsAreThePapersBev) {
  const BevGeometry bev;
  EXPECT_EQ(bev.width_px, 1354);
  EXPECT_EQ(bev.height_px, 1632);
  EXPECT_EQ(bev.metres_per_pixel, kM);
  EXPECT_NEAR(bev.width_m(), 14.25, 0.005);
  EXPECT_NEAR(bev.height_m(), 17.18, 0.005);
  expect_near(bev.base_link_px, {676.5, 815.5});  // the centre of the image
}

// DESIGN §5: the pixel of base_link and one step along each axis.
TEST(BevGeometry, PinsBaseLinkAndOneStepAlongEachAxis) {
  BevGeometry bev;
  bev.base_link_px = {676.5, 948.5};
  expect_near(bev.pixel_from_base({0.0, 0.0}), {676.5, 948.5});
  // x forward is up the image (v decreases), y left is to the image's left (u decreases).
  expect_near(bev.pixel_from_base({1.0, 0.0}), {676.5, 948.5 - 1.0 / kM});
  expect_near(bev.pixel_from_base({0.0, 1.0}), {676.5 - 1.0 / kM, 948.5});
  // One pixel right is m to the vehicle's right (-y); one pixel down is m to the rear (-x).
  expect_near(bev.base_from_pixel({677.5, 948.5}), {0.0, -kM});
  expect_near(bev.base_from_pixel({676.5, 949.5}), {-kM, 0.0});
  // The top-left pixel's centre lies ahead and to the left.
  expect_near(bev.base_from_pixel({0.0, 0.0}), {948.5 * kM, 676.5 * kM});
}

TEST(BevGeometry, PixelAndBaseAreInverse) {
  const BevGeometry bev;
  for (const Eigen::Vector2d& uv :
       {Eigen::Vector2d(0, 0), Eigen::Vector2d(1353, 1631), Eigen::Vector2d(100.25, 1200.75)}) {
    expect_near(bev.pixel_from_base(bev.base_from_pixel(uv)), uv);
  }
}

// Paper Eq. 3, 4: K⁻¹ [u, v, 1]ᵀ at z_c = 1 m, then T_vc, is the floor point.
TEST(BevGeometry, VirtualCameraAgreesWithThePixelMapping) {
  BevGeometry bev;
  bev.base_link_px = {600.0, 900.0};
  const Eigen::Matrix3d K = bev.K();
  EXPECT_EQ(K(0, 0), 1.0 / kM);
  EXPECT_EQ(K(1, 1), 1.0 / kM);
  EXPECT_EQ(K(0, 2), 600.0);
  EXPECT_EQ(K(1, 2), 900.0);
  EXPECT_EQ(K(2, 2), 1.0);
  const Eigen::Isometry3d T_base_bev = bev.T_base_bev();
  EXPECT_NEAR(T_base_bev.linear().determinant(), 1.0, 1e-12);
  for (const Eigen::Vector2d& uv :
       {Eigen::Vector2d(0, 0), Eigen::Vector2d(600, 900), Eigen::Vector2d(1000.5, 20.25)}) {
    const Eigen::Vector3d p_bev = K.inverse() * Eigen::Vector3d(uv.x(), uv.y(), 1.0) * 1.0;
    const Eigen::Vector3d p_base = T_base_bev * p_bev;
    EXPECT_NEAR(p_base.z(), 0.0, 1e-12);
    expect_near(p_base.head<2>(), bev.base_from_pixel(uv));
  }
}

}  // namespace
}  // namespace avm::rig
