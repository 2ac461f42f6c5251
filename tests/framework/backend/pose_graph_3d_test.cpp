// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/backend/pose_graph_3d.h"

#include <gtest/gtest.h>

#include <cmath>

namespace avm::backend {
namespace {

Pose3d pose(double x, double y, double z, const Eigen::Quaterniond& q) {
  Pose3d p;
  p.t = Eigen::Vector3d(x, y, z);
  p.q = q;
  return p;
}

Eigen::Quaterniond about_z(double angle) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
}

// e = [t; q_xyz] of Z⁻¹ (Xi⁻¹ Xj) with w ≥ 0: a relative rotation of 350° about z is the
// quaternion (w, z) = (cos 175°, sin 175°), w < 0, flipped to (−cos 175°, −sin 175°): the error's
// z is −sin(175°) = −sin(5°), the short way round.
TEST(PoseGraph3d, ErrorIsG2oDefinitionWithNonNegativeW) {
  PoseGraph3d g;
  g.add_node(0, pose(1, 0, 0, about_z(M_PI / 2)));
  g.add_node(1, pose(1, 2, 0.5, about_z(M_PI / 2) * about_z(350.0 * M_PI / 180)));
  Edge3d e;
  e.from = 0;
  e.to = 1;
  e.T_from_to = pose(1, 0, 0, Eigen::Quaterniond::Identity());
  e.information.diagonal() << 1, 2, 3, 4, 5, 6;
  g.add_edge(e);
  const Vector6d err = edge_error(e, g.pose(0), g.pose(1));
  EXPECT_NEAR(err(0), 1.0, 1e-12);  // Xi⁻¹Xj has t = (2, 0, 0.5)
  EXPECT_NEAR(err(1), 0.0, 1e-12);
  EXPECT_NEAR(err(2), 0.5, 1e-12);
  EXPECT_NEAR(err(5), -std::sin(5.0 * M_PI / 180), 1e-12);
  EXPECT_NEAR(g.chi2(), 1.0 + 3 * 0.25 + 6 * std::pow(std::sin(5.0 * M_PI / 180), 2), 1e-12);
}

TEST(PoseGraph3d, SolvesConsistentGraphExactly) {
  PoseGraph3d g;
  const Eigen::Quaterniond step =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  for (int k = 0; k < 5; ++k) {
    g.add_node(k, pose(0.1 * k, 0, 0, Eigen::Quaterniond::Identity()));
  }
  for (int k = 0; k < 4; ++k) {
    Edge3d e;
    e.from = k;
    e.to = k + 1;
    e.T_from_to = pose(1, 0.5, -0.2, step);
    g.add_edge(e);
  }
  Edge3d loop;  // 0 → 2 consistent with two steps
  loop.from = 0;
  loop.to = 2;
  loop.T_from_to = compose(pose(1, 0.5, -0.2, step), pose(1, 0.5, -0.2, step));
  g.add_edge(loop);
  const SolveReport r = g.solve();
  EXPECT_TRUE(r.converged) << r.termination;
  EXPECT_LT(r.final_chi2, 1e-18);
  EXPECT_TRUE(g.pose(0).q.isApprox(Eigen::Quaterniond::Identity()));
  EXPECT_NEAR(g.pose(0).t.norm(), 0.0, 0.0);
  EXPECT_NEAR(g.pose(4).q.norm(), 1.0, 1e-12);
}

}  // namespace
}  // namespace avm::backend
