// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/eval/run_accuracy.h"

#include <gtest/gtest.h>

#include <cmath>

#include "framework/io/tum_trajectory.h"

namespace avm::eval {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / name;
  fs::remove_all(p);
  fs::create_directories(p / "truth");
  return p;
}

// A straight 10 m drive; the estimate is 2 % short in x, so after SE(2) alignment (rotation
// and translation only, no scale) the residuals are those of a 2 % scale error.
void write_run(const fs::path& dir) {
  std::vector<io::StampedPose> truth, estimate;
  for (int i = 0; i <= 10; ++i) {
    io::StampedPose gt;
    gt.stamp_ns = 1'000'000'000LL + i * 100'000'000LL;
    gt.p_ref_body = {1.0 * i, 0.0, 0.0};
    io::StampedPose est = gt;
    est.p_ref_body = {0.98 * i, 0.0, 0.0};
    truth.push_back(gt);
    estimate.push_back(est);
  }
  io::write_tum_trajectory(dir / "truth/trajectory.tum", truth);
  io::write_tum_trajectory(dir / "trajectory.tum", estimate);
}

TEST(RunAccuracy, ComputesAteAndDriftFromTheRunDirectory) {
  const fs::path dir = fresh("accuracy_run");
  write_run(dir);
  const RunAccuracy a = evaluate_run_accuracy(dir);
  ASSERT_FALSE(a.not_evaluated.has_value());
  EXPECT_EQ(a.ate_se2.matched, 11u);
  // Residuals 0.02 (i - 5) after centring: RMSE 0.02 sqrt(110 / 11) = 0.02 sqrt(10).
  EXPECT_NEAR(a.ate_se2.translation_m.rmse, 0.02 * std::sqrt(10.0), 1e-12);
  // Anchored at the first pose: 0.2 m short after 10 m.
  EXPECT_NEAR(a.drift.drift_percent, 2.0, 1e-12);
  EXPECT_NE(to_string(a).find("drift 2 % of 10 m (end-point error 0.2 m)"), std::string::npos)
      << to_string(a);
}

TEST(RunAccuracy, SaysWhyThereAreNoFigures) {
  const fs::path dir = fresh("accuracy_no_truth");
  fs::remove_all(dir / "truth");
  EXPECT_EQ(to_string(evaluate_run_accuracy(dir)), "the source streams no ground truth");
}

}  // namespace
}  // namespace avm::eval
