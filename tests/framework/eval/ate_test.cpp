// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/eval/ate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace avm::eval {
namespace {

constexpr std::int64_t kMs = 1'000'000;

io::StampedPose At(std::int64_t stamp_ns, const Eigen::Vector3d& p) {
  io::StampedPose pose;
  pose.stamp_ns = stamp_ns;
  pose.p_ref_body = p;
  return pose;
}

Eigen::Isometry3d KnownTransform() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(0.9, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(-4.0, 7.5, 0.3);
  return T;
}

// Ground truth c + g_k with centred g = (+-2,0,0), (0,+-1,0), (0,0,+-3); the estimate is
// T^-1 (c + (1 + eps_k) g_k) with radial noise eps = 0.1, -0.3, 0.05 per pair. The noise sums
// to zero and the cross-covariance sum (1 + eps) g g^T = diag(8.8, 1.4, 18.9) is symmetric
// positive definite, so the optimal alignment is exactly T and the errors are |eps_k g_k|:
//   0.2, 0.2, 0.3, 0.3, 0.15, 0.15 [m]
//   RMSE = sqrt((2*0.04 + 2*0.09 + 2*0.0225) / 6) = sqrt(0.305 / 6) = 0.22546248764114...
//   mean = 1.3 / 6 = 0.21666...,  median = (0.2 + 0.2) / 2 = 0.2,  max = 0.3
struct NoisyCase {
  std::vector<io::StampedPose> ground_truth;
  std::vector<io::StampedPose> estimate;
};

NoisyCase MakeNoisyCase() {
  const Eigen::Vector3d c(10.0, 20.0, 1.0);
  const std::vector<Eigen::Vector3d> g = {{2, 0, 0},  {-2, 0, 0}, {0, 1, 0},
                                          {0, -1, 0}, {0, 0, 3},  {0, 0, -3}};
  const std::vector<double> eps = {0.1, 0.1, -0.3, -0.3, 0.05, 0.05};
  const Eigen::Isometry3d T_ref_world = KnownTransform().inverse();
  NoisyCase out;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const auto stamp = static_cast<std::int64_t>(k) * 100 * kMs;
    out.ground_truth.push_back(At(stamp, c + g[k]));
    // Estimates 4 ms late: within the default 10 ms association window.
    out.estimate.push_back(At(stamp + 4 * kMs, T_ref_world * (c + (1.0 + eps[k]) * g[k])));
  }
  out.estimate.push_back(At(2000 * kMs, Eigen::Vector3d::Zero()));  // no ground truth near it
  return out;
}

TEST(Ate, KnownTransformPlusKnownNoiseGivesTheHandComputedError) {
  const NoisyCase data = MakeNoisyCase();
  const AteResult r = compute_ate(data.ground_truth, data.estimate);
  EXPECT_EQ(r.matched, 6u);
  EXPECT_EQ(r.unmatched_ground_truth, 0u);
  EXPECT_EQ(r.unmatched_estimate, 1u);
  EXPECT_FALSE(r.alignment.degenerate);
  EXPECT_TRUE(r.alignment.T_world_ref.isApprox(KnownTransform(), 1e-12));
  EXPECT_NEAR(r.translation_m.rmse, std::sqrt(0.305 / 6.0), 1e-12);
  EXPECT_NEAR(r.translation_m.mean, 1.3 / 6.0, 1e-12);
  EXPECT_NEAR(r.translation_m.median, 0.2, 1e-12);
  EXPECT_NEAR(r.translation_m.max, 0.3, 1e-12);
  ASSERT_EQ(r.errors_m.size(), 6u);
  EXPECT_NEAR(r.errors_m[2], 0.3, 1e-12);
  EXPECT_EQ(r.stamps_ns[5], 500 * kMs);
}

TEST(Ate, WithoutAlignmentErrorsAreRawDistances) {
  // Estimate = ground truth shifted by (3, 4, 0): every error is 5 m.
  std::vector<io::StampedPose> gt;
  std::vector<io::StampedPose> est;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d p(k, k * k, 0.0);
    gt.push_back(At(kMs * 50 * k, p));
    est.push_back(At(kMs * 50 * k, p + Eigen::Vector3d(3, 4, 0)));
  }
  AteOptions options;
  options.alignment.mode = AlignmentMode::kNone;
  const AteResult none = compute_ate(gt, est, options);
  EXPECT_DOUBLE_EQ(none.translation_m.rmse, 5.0);
  EXPECT_DOUBLE_EQ(none.translation_m.max, 5.0);
  options.alignment.mode = AlignmentMode::kSE2;
  EXPECT_NEAR(compute_ate(gt, est, options).translation_m.rmse, 0.0, 1e-12);
}

TEST(Ate, StraightDriveIsFlaggedDegenerateButStillMeasured) {
  // A straight drive with a 0.1 m lateral offset: SE(3) cannot observe the roll about the line,
  // so it aligns centroids only; the offset is a translation, removed exactly.
  std::vector<io::StampedPose> gt;
  std::vector<io::StampedPose> est;
  for (int k = 0; k < 20; ++k) {
    gt.push_back(At(kMs * 100 * k, Eigen::Vector3d(k, 0, 0)));
    est.push_back(At(kMs * 100 * k, Eigen::Vector3d(k, 0.1, 0)));
  }
  const AteResult r = compute_ate(gt, est);
  EXPECT_TRUE(r.alignment.degenerate);
  EXPECT_FALSE(r.alignment.degenerate_reason.empty());
  EXPECT_NEAR(r.translation_m.rmse, 0.0, 1e-12);
}

TEST(Ate, ThrowsWhenNothingIsAssociated) {
  const std::vector<io::StampedPose> gt = {At(0, Eigen::Vector3d::Zero())};
  const std::vector<io::StampedPose> est = {At(kMs * 1000, Eigen::Vector3d::Zero())};
  EXPECT_THROW(compute_ate(gt, est), std::invalid_argument);
  EXPECT_THROW(compute_ate(MatchedTrajectory{}), std::invalid_argument);
}

}  // namespace
}  // namespace avm::eval
