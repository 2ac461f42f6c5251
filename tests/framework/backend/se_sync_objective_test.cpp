// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/backend/se_sync_objective.h"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

namespace avm::backend {
namespace {

TEST(SeSyncObjective, WeightsFollowSeSyncsReader) {
  Eigen::Matrix3d info2;
  info2 << 4, 0, 0, 0, 1, 0, 0, 0, 7;
  const SeSyncWeights w2 = se_sync_weights(info2);
  EXPECT_DOUBLE_EQ(w2.kappa, 7.0);
  EXPECT_DOUBLE_EQ(w2.tau, 2.0 / (0.25 + 1.0));
  Eigen::Matrix<double, 6, 6> info3 = Eigen::Matrix<double, 6, 6>::Identity();
  info3.diagonal() << 1, 2, 4, 10, 10, 20;
  const SeSyncWeights w3 = se_sync_weights(info3);
  EXPECT_DOUBLE_EQ(w3.tau, 3.0 / (1 + 0.5 + 0.25));
  EXPECT_DOUBLE_EQ(w3.kappa, 3.0 / (2 * (0.1 + 0.1 + 0.05)));
}

// ‖R(δ) − I‖_F² = 4 (1 − cos δ) for a planar rotation error δ.
TEST(SeSyncObjective, EvaluatesTheDefinition) {
  PoseGraph2d g;
  g.add_node(0, {0, 0, 0});
  g.add_node(1, {1, 1, 0.5});
  Edge2d e;
  e.from = 0;
  e.to = 1;
  e.T_from_to = Pose2d{1, 0, 0.2};
  e.information << 2, 0, 0, 0, 2, 0, 0, 0, 3;
  g.add_edge(e);
  EXPECT_NEAR(se_sync_objective(g), 3 * 4 * (1 - std::cos(0.3)) + 2.0 * 1.0, 1e-12);
}

// Minimizing F lowers F below what the χ² minimum gives, and solve() reports F as its objective.
TEST(SeSyncObjective, SolveMinimizesF) {
  PoseGraph2d g;
  for (int k = 0; k < 3; ++k) {
    g.add_node(k, {static_cast<double>(k), 0, 0});
  }
  for (const auto& [i, j, x] : {std::tuple{0, 1, 1.0}, {1, 2, 1.1}, {0, 2, 1.9}}) {
    Edge2d e;
    e.from = i;
    e.to = j;
    e.T_from_to = Pose2d{x, 0.1, 0.05};
    e.information << 10, 3, 0, 3, 20, 0, 0, 0, 5;
    g.add_edge(e);
  }
  PoseGraph2d by_chi2 = g;
  by_chi2.solve();
  SolveOptions options;
  options.objective = Objective::kSeSync;
  const SolveReport r = g.solve(options);
  EXPECT_NEAR(r.final_objective, se_sync_objective(g), 1e-12);
  EXPECT_LT(se_sync_objective(g), se_sync_objective(by_chi2));
  EXPECT_GT(g.chi2(), by_chi2.chi2());
}

}  // namespace
}  // namespace avm::backend
