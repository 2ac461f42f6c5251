// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/mapping/constraints.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "framework/rig/sdk_rig.h"

namespace avm::mapping {
namespace {

TEST(Constraints, PlanarCovarianceTakesTheXYRzBlock) {
  avm_covariance c{};
  for (int i = 0; i < 36; ++i) c.m[i] = i;
  const Eigen::Matrix3d p = rig::planar_covariance(c);
  EXPECT_EQ(p(0, 0), 0);
  EXPECT_EQ(p(0, 1), 1);
  EXPECT_EQ(p(0, 2), 5);
  EXPECT_EQ(p(1, 2), 11);
  EXPECT_EQ(p(2, 0), 30);
  EXPECT_EQ(p(2, 2), 35);
}

TEST(Constraints, InformationHasAFloorAndRejectsBadCovariances) {
  const Eigen::Matrix3d zero = Eigen::Matrix3d::Zero();
  const Eigen::Matrix3d info = information_of(zero);
  EXPECT_NEAR(info(0, 0), 1.0 / (kMinSigmaM * kMinSigmaM), 1e-6);
  EXPECT_NEAR(info(2, 2), 1.0 / (kMinSigmaRad * kMinSigmaRad), 1e-3);
  const Eigen::Matrix3d large = Eigen::Vector3d(1.0, 4.0, 0.01).asDiagonal();
  EXPECT_NEAR(information_of(large)(1, 1), 1.0 / (4.0 + kMinSigmaM * kMinSigmaM), 1e-12);
  Eigen::Matrix3d negative = large;
  negative(0, 0) = -1.0;
  EXPECT_THROW(information_of(negative), std::invalid_argument);
  Eigen::Matrix3d nan = large;
  nan(1, 2) = std::nan("");
  EXPECT_THROW(information_of(nan), std::invalid_argument);
}

TEST(Constraints, KinematicConstraintWeighsOnlyWhatWasObserved) {
  avm_preintegration p{};
  p.T_from_to.translation[0] = 1.5;
  const double yaw = 0.2;
  p.T_from_to.rotation_xyzw[2] = std::sin(yaw / 2);
  p.T_from_to.rotation_xyzw[3] = std::cos(yaw / 2);
  for (int i = 0; i < 6; ++i) p.covariance.m[i * 7] = 0.01;
  p.observed = AVM_PREINTEGRATION_ROTATION;  // the imu mode: no translation
  const std::optional<RelativeConstraint> c = kinematic_constraint(p);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->T_from_to.x, 1.5, 1e-12);
  EXPECT_NEAR(c->T_from_to.theta, yaw, 1e-12);
  EXPECT_LT(c->information(0, 0), 2 * kUnobservedInformation);
  EXPECT_NEAR(c->information(2, 2), 1.0 / (0.01 + kMinSigmaRad * kMinSigmaRad), 1e-6);
  p.observed = 0;
  EXPECT_FALSE(kinematic_constraint(p));
}

// Without "Add." the tracking edge takes the kinematic information only along the directions
// the matcher did not measure; with it, or without kinematic data, it is left alone.
TEST(Constraints, TrackingInformationTakesThePredictionWhereTheMatchIsDegenerate) {
  const double a = 0.5;  // the degenerate direction: (cos a, sin a, 0), an aisle at 29°
  const Eigen::Vector3d along(std::cos(a), std::sin(a), 0.0);
  const Eigen::Vector3d across(-std::sin(a), std::cos(a), 0.0);
  const Eigen::Vector3d yaw(0.0, 0.0, 1.0);
  MappingKeyframe kf;
  kf.id = 7;
  kf.tracking =
      RelativeConstraint{{1.0, 0.0, 0.0},
                         1e-4 * along * along.transpose() + 1e4 * across * across.transpose() +
                             1e6 * yaw * yaw.transpose()};
  kf.kinematic =
      RelativeConstraint{{1.0, 0.0, 0.0}, Eigen::Vector3d(400.0, 100.0, 2e4).asDiagonal()};
  const Eigen::Matrix3d tracked = kf.tracking->information;
  EXPECT_TRUE(tracking_information(kf, true).isApprox(tracked));

  const Eigen::Matrix3d filled = tracking_information(kf, false);
  const Eigen::Vector3d k_along = kf.kinematic->information * along;
  EXPECT_NEAR(along.dot(filled * along), 1e-4 + along.dot(k_along), 1e-6);
  EXPECT_NEAR(across.dot(filled * across), 1e4, 1e-6);  // measured: unchanged
  EXPECT_NEAR(yaw.dot(filled * yaw), 1e6, 1e-4);
  EXPECT_NEAR((filled * across).dot(along), 0.0, 1e-6);  // nothing couples into the measured
  EXPECT_TRUE(filled.isApprox(filled.transpose()));

  kf.kinematic.reset();
  EXPECT_TRUE(tracking_information(kf, false).isApprox(tracked));
  kf.tracking.reset();
  EXPECT_THROW(tracking_information(kf, false), std::invalid_argument);
}

// The propagated covariance of a chain matches a Monte-Carlo estimate to first order.
TEST(Constraints, ComposeCovarianceMatchesSampling) {
  const Pose2d T_ab{2.0, 1.0, 0.3}, T_bc{3.0, -1.0, 0.5};
  const Eigen::Matrix3d S_ab = Eigen::Vector3d(1e-4, 2e-4, 1e-5).asDiagonal();
  const Eigen::Matrix3d S_bc = Eigen::Vector3d(3e-4, 1e-4, 2e-5).asDiagonal();
  const Eigen::Matrix3d S = compose_covariance(S_ab, T_bc, S_bc);
  const Pose2d T_ac = backend::compose(T_ab, T_bc);
  Eigen::Matrix3d sampled = Eigen::Matrix3d::Zero();
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const auto g = [&](int k) {  // deterministic unit-variance samples (sum of uniforms)
      double s = 0.0;
      for (int j = 0; j < 12; ++j) {
        const double v = std::sin(12.9898 * (i * 12 + j) + 78.233 * k) * 43758.5453;
        s += v - std::floor(v);
      }
      return s - 6.0;
    };
    const Eigen::Vector3d d1(std::sqrt(S_ab(0, 0)) * g(0), std::sqrt(S_ab(1, 1)) * g(1),
                             std::sqrt(S_ab(2, 2)) * g(2));
    const Eigen::Vector3d d2(std::sqrt(S_bc(0, 0)) * g(3), std::sqrt(S_bc(1, 1)) * g(4),
                             std::sqrt(S_bc(2, 2)) * g(5));
    const Pose2d a = backend::compose(T_ab, {d1.x(), d1.y(), d1.z()});
    const Pose2d b = backend::compose(T_bc, {d2.x(), d2.y(), d2.z()});
    const Pose2d e = backend::compose(backend::inverse(T_ac), backend::compose(a, b));
    const Eigen::Vector3d v(e.x, e.y, e.theta);
    sampled += v * v.transpose() / n;
  }
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(sampled(r, c), S(r, c), 0.06 * std::sqrt(S(r, r) * S(c, c))) << r << "," << c;
    }
  }
}

}  // namespace
}  // namespace avm::mapping
