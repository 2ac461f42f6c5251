// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/backend/initialization.h"

#include <gtest/gtest.h>

#include <cmath>

#include "framework/backend/g2o_io.h"

namespace avm::backend {
namespace {

// A noise-free square loop with a diagonal: both initializations recover it exactly.
PoseGraph2d square(bool keep_truth) {
  const Pose2d truth[4] = {{0, 0, 0}, {1, 0, M_PI / 2}, {1, 1, M_PI}, {0, 1, -M_PI / 2}};
  PoseGraph2d g;
  for (int k = 0; k < 4; ++k) {
    g.add_node(k, keep_truth ? truth[k] : Pose2d{});
  }
  for (const auto& [i, j] : {std::pair{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}}) {
    Edge2d e;
    e.from = i;
    e.to = j;
    e.T_from_to = compose(inverse(truth[i]), truth[j]);
    g.add_edge(e);
  }
  return g;
}

TEST(Initialization, RecoversNoiseFreeGraphsExactly) {
  const PoseGraph2d truth = square(true);
  for (const Initialization init : {Initialization::kOdometry, Initialization::kChordal}) {
    PoseGraph2d g = square(false);
    const InitializationReport r = initialize(init, &g);
    EXPECT_EQ(r.initialized, 3) << initialization_name(init);
    EXPECT_EQ(r.unreached, 0);
    EXPECT_LT(g.chi2(), 1e-20) << initialization_name(init);
    for (const auto& [id, p] : truth.nodes()) {
      EXPECT_NEAR(g.pose(id).x, p.x, 1e-12) << initialization_name(init) << " node " << id;
      EXPECT_NEAR(g.pose(id).y, p.y, 1e-12);
      EXPECT_NEAR(wrap_angle(g.pose(id).theta - p.theta), 0.0, 1e-12);
    }
  }
}

TEST(Initialization, CountsNodesNotConnectedToTheGauge) {
  PoseGraph2d g = square(false);
  g.add_node(9, {5, 5, 0});
  for (const Initialization init : {Initialization::kOdometry, Initialization::kChordal}) {
    PoseGraph2d copy = g;
    EXPECT_EQ(initialize(init, &copy).unreached, 1);
    EXPECT_EQ(copy.pose(9).x, 5.0);
  }
}

TEST(Initialization, ParsesNames) {
  EXPECT_EQ(parse_initialization("chordal"), Initialization::kChordal);
  EXPECT_THROW(parse_initialization("magic"), std::invalid_argument);
}

// On edge-only files the chordal start is already near the optimum; the odometry chain is far
// from it (figures in docs/pose-graph.md).
TEST(Initialization, ChordalStartsCloseOnEdgeOnlyFiles) {
  G2oGraph chordal = read_g2o(AVM_TEST_DATA_DIR "/posegraph/CSAIL.g2o");
  G2oGraph odometry = chordal;
  initialize_chordal(&chordal.graph_2d);
  initialize_odometry(&odometry.graph_2d);
  EXPECT_LT(chordal.graph_2d.chi2(), 42.0);  // 41.07; the optimum is 40.56
  EXPECT_GT(odometry.graph_2d.chi2(), 1e6);  // 2.2e6
}

TEST(Initialization, ChordalIn3d) {
  G2oGraph g = read_g2o(AVM_TEST_DATA_DIR "/posegraph/smallGrid3D.g2o");
  const double from_vertices = g.graph_3d.chi2();
  const InitializationReport r = initialize_chordal(&g.graph_3d);
  EXPECT_EQ(r.initialized, 124);
  EXPECT_LT(g.graph_3d.chi2(), 0.02 * from_vertices);  // 1184 vs 115958
}

}  // namespace
}  // namespace avm::backend
