// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/eval/alignment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace avm::eval {
namespace {

Eigen::Isometry3d MakeTransform(double yaw, double pitch, double roll, const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = t;
  return T;
}

// A small non-planar cloud: a garage-like loop with some height change.
Eigen::Matrix3Xd Cloud() {
  Eigen::Matrix3Xd p(3, 8);
  p << 0, 10, 20, 20, 10, 0, -5, 3,  //
      0, 0, 1, 12, 13, 12, 6, 4,     //
      0, 0.2, 0.5, 1.0, 0.8, 0.4, 0.1, -0.3;
  return p;
}

Eigen::Matrix3Xd Apply(const Eigen::Isometry3d& T, const Eigen::Matrix3Xd& p) {
  return (T * p.colwise().homogeneous()).topRows<3>();
}

TEST(Alignment, Se3RecoversAKnownTransform) {
  const Eigen::Isometry3d T_world_ref = MakeTransform(0.7, -0.2, 0.1, {5.0, -3.0, 1.5});
  const Eigen::Matrix3Xd p_ref = Cloud();
  const Alignment a = align_positions(Apply(T_world_ref, p_ref), p_ref);
  EXPECT_EQ(a.mode, AlignmentMode::kSE3);
  EXPECT_FALSE(a.degenerate);
  EXPECT_EQ(a.degenerate_reason, "");
  EXPECT_EQ(a.point_count, 8u);
  EXPECT_TRUE(a.T_world_ref.isApprox(T_world_ref, 1e-12)) << a.T_world_ref.matrix();
}

TEST(Alignment, Se2RecoversYawXyAndTheMeanZOffset) {
  const Eigen::Isometry3d T_world_ref = MakeTransform(-2.5, 0.0, 0.0, {-7.0, 4.0, 0.25});
  const Eigen::Matrix3Xd p_ref = Cloud();
  AlignmentOptions options;
  options.mode = AlignmentMode::kSE2;
  const Alignment a = align_positions(Apply(T_world_ref, p_ref), p_ref, options);
  EXPECT_FALSE(a.degenerate);
  EXPECT_TRUE(a.T_world_ref.isApprox(T_world_ref, 1e-12)) << a.T_world_ref.matrix();
}

TEST(Alignment, Se2RotatesOnlyAboutZ) {
  // Ground truth tilted by 0.1 rad of roll: SE(2) cannot represent it and keeps R(2,2) = 1.
  const Eigen::Matrix3Xd p_ref = Cloud();
  AlignmentOptions options;
  options.mode = AlignmentMode::kSE2;
  const Alignment a =
      align_positions(Apply(MakeTransform(0.3, 0.0, 0.1, {1.0, 2.0, 3.0}), p_ref), p_ref, options);
  EXPECT_EQ(a.T_world_ref.linear()(2, 2), 1.0);
  EXPECT_EQ(a.T_world_ref.linear()(0, 2), 0.0);
}

Eigen::Matrix3Xd StraightDrive() {
  Eigen::Matrix3Xd p(3, 11);
  for (int k = 0; k <= 10; ++k) {
    p.col(k) = Eigen::Vector3d(k, 0.0, 0.0);
  }
  return p;
}

TEST(Alignment, Se3ReportsAStraightDriveAsDegenerateAndAlignsCentroids) {
  const Eigen::Matrix3Xd p_ref = StraightDrive();
  const Eigen::Isometry3d T = MakeTransform(0.5, 0.0, 0.0, {1.0, 2.0, 0.0});
  const Alignment a = align_positions(Apply(T, p_ref), p_ref);
  EXPECT_TRUE(a.degenerate);
  // RMS distance from the centroid along the line: sqrt(sum_{k=0..10} (k-5)^2 / 11) = sqrt(10).
  EXPECT_EQ(a.degenerate_reason,
            "estimated positions are collinear (spread 0.000 m across vs 3.162 m along the "
            "principal axis)");
  EXPECT_TRUE(a.T_world_ref.linear().isIdentity(0.0));
  // Centroid of p_ref is (5, 0, 0); of T * p_ref, T * (5, 0, 0).
  const Eigen::Vector3d expected = T * Eigen::Vector3d(5, 0, 0) - Eigen::Vector3d(5, 0, 0);
  EXPECT_TRUE(a.T_world_ref.translation().isApprox(expected, 1e-12));
}

TEST(Alignment, Se3ReportsCollinearGroundTruthToo) {
  // Ground truth k = 0..7 on the x axis: RMS spread sqrt(sum (k - 3.5)^2 / 8) = sqrt(5.25).
  const Alignment a = align_positions(StraightDrive().leftCols(8), Cloud());
  EXPECT_TRUE(a.degenerate);
  EXPECT_EQ(a.degenerate_reason,
            "ground-truth positions are collinear (spread 0.000 m across vs 2.291 m along the "
            "principal axis)");
}

TEST(Alignment, Se3NeedsThreePoints) {
  Eigen::Matrix3Xd p(3, 2);
  p << 0, 1, 0, 0, 0, 1;
  const Alignment a = align_positions(p, p);
  EXPECT_TRUE(a.degenerate);
  EXPECT_EQ(a.degenerate_reason, "2 point pair(s); SE(3) alignment needs at least 3 non-collinear");
  EXPECT_TRUE(a.T_world_ref.isApprox(Eigen::Isometry3d::Identity()));
}

TEST(Alignment, Se2ObservesYawFromAStraightDrive) {
  // In the plane a line fixes the yaw: not degenerate.
  const Eigen::Matrix3Xd p_ref = StraightDrive();
  const Eigen::Isometry3d T = MakeTransform(1.2, 0.0, 0.0, {3.0, -1.0, 0.5});
  AlignmentOptions options;
  options.mode = AlignmentMode::kSE2;
  const Alignment a = align_positions(Apply(T, p_ref), p_ref, options);
  EXPECT_FALSE(a.degenerate);
  EXPECT_TRUE(a.T_world_ref.isApprox(T, 1e-12));
}

TEST(Alignment, Se2ReportsCoincidentPositions) {
  Eigen::Matrix3Xd p_ref(3, 3);
  p_ref << 1, 1, 1, 2, 2, 2, 0, 1, 2;  // one x-y position, different heights
  AlignmentOptions options;
  options.mode = AlignmentMode::kSE2;
  const Alignment a = align_positions(Cloud().leftCols(3), p_ref, options);
  EXPECT_TRUE(a.degenerate);
  EXPECT_EQ(a.degenerate_reason, "estimated x-y positions coincide (spread 0.000 m)");
  Eigen::Matrix3Xd one(3, 1);
  one << 1, 2, 3;
  const Alignment single = align_positions(one, Eigen::Matrix3Xd::Zero(3, 1), options);
  EXPECT_TRUE(single.degenerate);
  EXPECT_EQ(single.degenerate_reason,
            "1 point pair; SE(2) alignment needs at least 2 at distinct x-y positions");
  EXPECT_TRUE(single.T_world_ref.translation().isApprox(Eigen::Vector3d(1, 2, 3)));
}

TEST(Alignment, NoneIsIdentity) {
  AlignmentOptions options;
  options.mode = AlignmentMode::kNone;
  const Eigen::Matrix3Xd p = Cloud();
  const Alignment a = align_positions(Apply(MakeTransform(1, 0, 0, {1, 1, 1}), p), p, options);
  EXPECT_FALSE(a.degenerate);
  EXPECT_TRUE(a.T_world_ref.isApprox(Eigen::Isometry3d::Identity(), 0.0));
}

TEST(Alignment, RejectsInvalidInput) {
  EXPECT_THROW(align_positions(Cloud(), Cloud().leftCols(7)), std::invalid_argument);
  EXPECT_THROW(align_positions(Eigen::Matrix3Xd(3, 0), Eigen::Matrix3Xd(3, 0)),
               std::invalid_argument);
  Eigen::Matrix3Xd nan = Cloud();
  nan(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(align_positions(Cloud(), nan), std::invalid_argument);
}

TEST(Alignment, ModeNamesRoundTrip) {
  for (const AlignmentMode mode :
       {AlignmentMode::kNone, AlignmentMode::kSE2, AlignmentMode::kSE3}) {
    EXPECT_EQ(parse_alignment_mode(to_string(mode)), mode);
  }
  try {
    parse_alignment_mode("sim3");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown alignment 'sim3': expected none, se2 or se3");
  }
}

}  // namespace
}  // namespace avm::eval
