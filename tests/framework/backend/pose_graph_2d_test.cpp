// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/backend/pose_graph_2d.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace avm::backend {
namespace {

using ::testing::HasSubstr;

Edge2d edge(NodeId from, NodeId to, const Pose2d& z) {
  Edge2d e;
  e.from = from;
  e.to = to;
  e.T_from_to = z;
  return e;
}

TEST(PoseGraph2d, WrapsAnglesIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(wrap_angle(-M_PI), M_PI);
  EXPECT_NEAR(wrap_angle(3 * M_PI / 2), -M_PI / 2, 1e-15);
}

// χ² = eᵀΩe with e = t2v(Z⁻¹ (Xi⁻¹ Xj)), worked by hand: Xi = (1, 0, π/2), Xj = (1, 2, π/2)
// gives Xi⁻¹Xj = (2, 0, 0); Z = (1, 0, 0.1) gives e = (R(−0.1) (1, 0), −0.1).
TEST(PoseGraph2d, Chi2IsG2oDefinition) {
  PoseGraph2d g;
  g.add_node(0, {1, 0, M_PI / 2});
  g.add_node(1, {1, 2, M_PI / 2});
  Edge2d e = edge(0, 1, {1, 0, 0.1});
  e.information << 4, 1, 0, 1, 3, 0, 0, 0, 100;
  g.add_edge(e);
  const Eigen::Vector3d err = edge_error(e, g.pose(0), g.pose(1));
  const double c = std::cos(0.1);
  const double s = std::sin(0.1);
  EXPECT_NEAR(err.x(), c, 1e-15);
  EXPECT_NEAR(err.y(), -s, 1e-15);
  EXPECT_NEAR(err.z(), -0.1, 1e-15);
  EXPECT_NEAR(g.chi2(), 4 * c * c - 2 * c * s + 3 * s * s + 100 * 0.01, 1e-12);
}

TEST(PoseGraph2d, AngleErrorIsWrapped) {
  PoseGraph2d g;
  g.add_node(0, {0, 0, 3.1});
  g.add_node(1, {0, 0, -3.1});
  g.add_edge(edge(0, 1, {0, 0, 0}));
  EXPECT_NEAR(g.chi2(), std::pow(2 * M_PI - 6.2, 2), 1e-12);
}

TEST(PoseGraph2d, SolvesConsistentLoopExactlyAndKeepsGauge) {
  PoseGraph2d g;
  const Pose2d truth[4] = {{0, 0, 0}, {1, 0, M_PI / 2}, {1, 1, M_PI}, {0, 1, -M_PI / 2}};
  for (int k = 0; k < 4; ++k) {
    g.add_node(k, {truth[k].x + 0.2 * k, truth[k].y - 0.1 * k, truth[k].theta + 0.1 * k});
  }
  for (int k = 0; k < 4; ++k) {
    g.add_edge(edge(k, (k + 1) % 4, {1, 0, M_PI / 2}));  // a unit square
  }
  const SolveReport r = g.solve();
  EXPECT_TRUE(r.converged) << r.termination;
  EXPECT_GT(r.initial_chi2, 1.0);
  EXPECT_LT(r.final_chi2, 1e-20);
  EXPECT_NEAR(r.final_objective, r.final_chi2, 1e-20);
  EXPECT_EQ(g.pose(0).x, 0.0);  // node 0 (smallest id) is the gauge
  EXPECT_NEAR(g.pose(2).x, 1.0, 1e-9);
  EXPECT_NEAR(g.pose(2).y, 1.0, 1e-9);
  EXPECT_NEAR(std::abs(g.pose(2).theta), M_PI, 1e-9);
}

TEST(PoseGraph2d, IncrementalAdditionAndExplicitGauge) {
  PoseGraph2d g;
  g.add_node(5, {0, 0, 0});
  g.add_node(6, {0, 0, 0});
  g.add_edge(edge(5, 6, {1, 0, 0}));
  g.set_fixed(6);
  g.solve();
  EXPECT_EQ(g.pose(6).x, 0.0);
  EXPECT_NEAR(g.pose(5).x, -1.0, 1e-9);
  g.add_node(7, {0, 0, 0});
  g.add_edge(edge(6, 7, {0, 2, 0}));
  const SolveReport r = g.solve();
  EXPECT_LT(r.final_chi2, 1e-18);
  EXPECT_NEAR(g.pose(7).y, 2.0, 1e-9);
}

TEST(PoseGraph2d, RobustLossDownweightsAnOutlier) {
  auto build = [](RobustLossType type) {
    PoseGraph2d g;
    for (int k = 0; k < 3; ++k) {
      g.add_node(k, {static_cast<double>(k), 0, 0});
    }
    g.add_edge(edge(0, 1, {1, 0, 0}));
    g.add_edge(edge(1, 2, {1, 0, 0}));
    Edge2d outlier = edge(0, 2, {10, 0, 0});
    outlier.loss = RobustLoss{type, 0.1};
    g.add_edge(outlier);
    g.solve();
    return g.pose(2).x;
  };
  EXPECT_GT(build(RobustLossType::kNone), 5.0);  // the outlier pulls hard
  EXPECT_LT(build(RobustLossType::kCauchy), 2.1);
  EXPECT_LT(build(RobustLossType::kHuber), 3.0);
}

TEST(PoseGraph2d, RejectsBadEdgesAndOptions) {
  PoseGraph2d g;
  g.add_node(0, {});
  EXPECT_THROW(g.add_node(0, {}), std::invalid_argument);
  g.add_node(1, {});
  EXPECT_THROW(g.add_edge(edge(0, 2, {})), std::invalid_argument);
  EXPECT_THROW(g.add_edge(edge(1, 1, {})), std::invalid_argument);
  Edge2d e = edge(0, 1, {});
  e.information(2, 2) = -1;
  try {
    g.add_edge(e);
    FAIL() << "a non-PD information matrix was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(error.what(), HasSubstr("not positive definite"));
  }
  SolveOptions options;
  options.num_threads = 0;
  options.max_iterations = -1;
  try {
    g.solve(options);
    FAIL() << "bad options were accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(error.what(), HasSubstr("num_threads"));
    EXPECT_THAT(error.what(), HasSubstr("max_iterations"));
  }
}

}  // namespace
}  // namespace avm::backend
