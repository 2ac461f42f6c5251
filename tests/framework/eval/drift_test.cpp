// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/eval/drift.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace avm::eval {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::int64_t kMs = 1'000'000;

Eigen::Isometry3d Planar(double x, double y, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, 0.0);
  return T;
}

TEST(Drift, EndPointErrorOverPathLengthAfterAnchoringAtTheFirstPose) {
  // Ground truth: 100 m straight along x in 1 m steps. The estimate lives in another frame
  // (T_ref_world, arbitrary) and overestimates distance by 2% with a lateral error growing to
  // 1.5 m; its last heading is 1 deg off. Anchoring at the first pose removes T_ref_world
  // exactly: the end-point error is |(2, 1.5)| = 2.5 m over a 100 m path, 2.5%.
  const Eigen::Isometry3d T_ref_world = Planar(-30.0, 12.0, 2.0);
  std::vector<io::StampedPose> gt;
  std::vector<io::StampedPose> est;
  for (int k = 0; k <= 100; ++k) {
    const std::int64_t stamp = kMs * 100 * k;
    gt.push_back(io::StampedPose::from_isometry(stamp, Planar(k, 0.0, 0.0)));
    const double yaw = k == 100 ? kPi / 180.0 : 0.0;
    est.push_back(
        io::StampedPose::from_isometry(stamp, T_ref_world * Planar(1.02 * k, 0.015 * k, yaw)));
  }
  const DriftResult r = compute_drift(gt, est);
  EXPECT_EQ(r.matched, 101u);
  EXPECT_NEAR(r.path_length_m, 100.0, 1e-12);
  EXPECT_NEAR(r.endpoint_translation_error_m, 2.5, 1e-9);
  EXPECT_NEAR(r.drift_percent, 2.5, 1e-9);
  EXPECT_NEAR(r.endpoint_rotation_error_deg, 1.0, 1e-9);
  EXPECT_TRUE(r.T_world_ref.isApprox(T_ref_world.inverse(), 1e-12));
}

TEST(Drift, StationaryGroundTruthHasUndefinedDriftButAnEndPointError) {
  std::vector<io::StampedPose> gt;
  std::vector<io::StampedPose> est;
  for (int k = 0; k < 3; ++k) {
    gt.push_back(io::StampedPose::from_isometry(k * kMs * 100, Planar(5.0, 5.0, 0.0)));
    est.push_back(io::StampedPose::from_isometry(k * kMs * 100, Planar(0.3 * k, 0.4 * k, 0.0)));
  }
  const DriftResult r = compute_drift(gt, est);
  EXPECT_EQ(r.path_length_m, 0.0);
  EXPECT_NEAR(r.endpoint_translation_error_m, 1.0, 1e-12);
  EXPECT_TRUE(std::isnan(r.drift_percent));
}

TEST(Drift, ThrowsOnEmptyInput) {
  EXPECT_THROW(compute_drift({}, {}), std::invalid_argument);
  EXPECT_THROW(compute_drift(MatchedTrajectory{}), std::invalid_argument);
}

}  // namespace
}  // namespace avm::eval
