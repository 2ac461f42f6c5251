// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/eval/relative_pose_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace avm::eval {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::int64_t kMs = 1'000'000;

io::StampedPose Planar(std::int64_t stamp_ns, double x, double y, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, 0.0);
  return io::StampedPose::from_isometry(stamp_ns, T);
}

// A 10 m x 10 m square driven counter-clockwise from (0, 0) in 1 m steps (41 poses, the last
// back at the start), heading along each side; `scale` multiplies every position.
std::vector<io::StampedPose> Square(double scale) {
  std::vector<io::StampedPose> poses;
  const double corner_x[] = {0, 10, 10, 0};
  const double corner_y[] = {0, 0, 10, 10};
  const double dir_x[] = {1, 0, -1, 0};
  const double dir_y[] = {0, 1, 0, -1};
  for (int k = 0; k <= 40; ++k) {
    const int side = k < 40 ? k / 10 : 3;
    const int a = k - 10 * side;
    poses.push_back(Planar(kMs * 100 * k, scale * (corner_x[side] + a * dir_x[side]),
                           scale * (corner_y[side] + a * dir_y[side]), side * kPi / 2));
  }
  return poses;
}

TEST(Rpe, SquareWithOnePercentScaleErrorGivesTheHandComputedError) {
  // Estimated positions are 1.01 x the true ones, rotations exact. Then E = dT_gt^-1 dT_est has
  // no rotation and |t(E)| = 0.01 |p_j - p_i|, 1% of the chord. For d = 10 m the segments are
  // j = i + 10, i = 0..30 (31 segments); a start m = i mod 10 metres into a side ends m metres
  // into the next, chord^2 = (10 - m)^2 + m^2. m = 0 occurs 4 times (chord^2 100), m = 1..9
  // three times each: sum chord^2 = 400 + 3 * 2 * sum_{m=1..9} m^2 = 400 + 6 * 285 = 2110.
  //   translation RMSE = 0.01 * sqrt(2110 / 31) = 0.0825012... m = 0.825012 % of 10 m
  //   max: the chord 10 m of a side, 0.1 m.
  RpeOptions options;
  options.segment_lengths_m = {10.0, 40.0, 100.0};
  const RpeResult r = compute_rpe(Square(1.0), Square(1.01), options);
  EXPECT_EQ(r.matched, 41u);
  EXPECT_DOUBLE_EQ(r.path_length_m, 40.0);
  ASSERT_EQ(r.segments.size(), 3u);

  const RpeSegmentResult& d10 = r.segments[0];
  EXPECT_EQ(d10.segment_length_m, 10.0);
  EXPECT_EQ(d10.segment_count, 31u);
  EXPECT_NEAR(d10.translation_rmse_m, 0.01 * std::sqrt(2110.0 / 31.0), 1e-12);
  EXPECT_NEAR(d10.translation_rmse_percent, 100.0 * 0.01 * std::sqrt(2110.0 / 31.0) / 10.0, 1e-10);
  EXPECT_NEAR(d10.translation_max_m, 0.1, 1e-12);
  EXPECT_NEAR(d10.rotation_rmse_deg, 0.0, 1e-9);
  EXPECT_NEAR(d10.rotation_deg_per_100m, 0.0, 1e-9);

  // d = 40 m: the only segment is the whole loop, chord 0: error 0.
  EXPECT_EQ(r.segments[1].segment_count, 1u);
  EXPECT_NEAR(r.segments[1].translation_rmse_m, 0.0, 1e-12);

  // d = 100 m: longer than the path, no full segment.
  const RpeSegmentResult& d100 = r.segments[2];
  EXPECT_EQ(d100.segment_count, 0u);
  EXPECT_TRUE(std::isnan(d100.translation_rmse_m));
  EXPECT_TRUE(std::isnan(d100.translation_rmse_percent));
  EXPECT_TRUE(std::isnan(d100.rotation_deg_per_100m));
}

TEST(Rpe, HeadingDriftGivesTheHandComputedRotationAndTranslationError) {
  // Straight drive along x, 1 m steps, 21 poses; the estimate has exact positions and a heading
  // error of 0.001 rad per metre, delta_k = 0.001 k. For d = 10 m (i = 0..10, 11 segments) the
  // rotation error is delta_j - delta_i = 0.01 rad = 0.572958 deg, i.e. 5.72958 deg / 100 m.
  // The estimate sees the 10 m step rotated by -delta_i: |t(E)| = 2 * 10 * sin(delta_i / 2).
  std::vector<io::StampedPose> gt;
  std::vector<io::StampedPose> est;
  for (int k = 0; k <= 20; ++k) {
    gt.push_back(Planar(kMs * 100 * k, k, 0.0, 0.0));
    est.push_back(Planar(kMs * 100 * k, k, 0.0, 0.001 * k));
  }
  RpeOptions options;
  options.segment_lengths_m = {10.0};
  const RpeSegmentResult s = compute_rpe(gt, est, options).segments.at(0);
  EXPECT_EQ(s.segment_count, 11u);
  EXPECT_NEAR(s.rotation_rmse_deg, 0.01 * 180.0 / kPi, 1e-9);
  EXPECT_NEAR(s.rotation_max_deg, 0.01 * 180.0 / kPi, 1e-9);
  EXPECT_NEAR(s.rotation_deg_per_100m, 0.01 * 180.0 / kPi * 10.0, 1e-8);
  double sum_squares = 0.0;
  for (int i = 0; i <= 10; ++i) {
    sum_squares += std::pow(20.0 * std::sin(0.0005 * i), 2);
  }
  EXPECT_NEAR(s.translation_rmse_m, std::sqrt(sum_squares / 11.0), 1e-12);
  EXPECT_NEAR(s.translation_max_m, 20.0 * std::sin(0.005), 1e-12);
}

TEST(Rpe, IsInvariantToARigidTransformOfTheEstimate) {
  std::vector<io::StampedPose> est = Square(1.01);
  Eigen::Isometry3d T_other_ref = Eigen::Isometry3d::Identity();
  T_other_ref.linear() = Eigen::AngleAxisd(1.0, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  T_other_ref.translation() = Eigen::Vector3d(100, -50, 3);
  std::vector<io::StampedPose> moved;
  moved.reserve(est.size());
  for (const io::StampedPose& pose : est) {
    moved.push_back(io::StampedPose::from_isometry(pose.stamp_ns, T_other_ref * pose.T_ref_body()));
  }
  const RpeSegmentResult a = compute_rpe(Square(1.0), est).segments.at(0);
  const RpeSegmentResult b = compute_rpe(Square(1.0), moved).segments.at(0);
  EXPECT_EQ(a.segment_count, b.segment_count);
  EXPECT_NEAR(a.translation_rmse_m, b.translation_rmse_m, 1e-10);
  EXPECT_NEAR(a.rotation_rmse_deg, b.rotation_rmse_deg, 1e-7);
}

TEST(Rpe, RejectsInvalidSegmentLengths) {
  RpeOptions options;
  options.segment_lengths_m = {10.0, 0.0};
  EXPECT_THROW(compute_rpe(Square(1.0), Square(1.0), options), std::invalid_argument);
  options.segment_lengths_m = {std::nan("")};
  EXPECT_THROW(compute_rpe(Square(1.0), Square(1.0), options), std::invalid_argument);
}

TEST(Rpe, cumulative_path_length) {
  std::vector<Eigen::Isometry3d> T(3, Eigen::Isometry3d::Identity());
  T[1].translation() = Eigen::Vector3d(3, 4, 0);
  T[2].translation() = Eigen::Vector3d(3, 4, 2);
  EXPECT_EQ(cumulative_path_length(T), (std::vector<double>{0.0, 5.0, 7.0}));
}

}  // namespace
}  // namespace avm::eval
