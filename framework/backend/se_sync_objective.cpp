// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/backend/se_sync_objective.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace avm::backend {
namespace {

Eigen::Matrix2d rotation_2d(double theta) { return Eigen::Rotation2Dd(theta).toRotationMatrix(); }

}  // namespace

SeSyncWeights se_sync_weights(const Eigen::Matrix3d& information_se2) {
  SeSyncWeights w;
  w.kappa = information_se2(2, 2);
  w.tau = 2.0 / information_se2.topLeftCorner<2, 2>().inverse().trace();
  return w;
}

SeSyncWeights se_sync_weights(const Eigen::Matrix<double, 6, 6>& information_se3) {
  SeSyncWeights w;
  w.tau = 3.0 / information_se3.topLeftCorner<3, 3>().inverse().trace();
  w.kappa = 3.0 / (2.0 * information_se3.bottomRightCorner<3, 3>().inverse().trace());
  return w;
}

double se_sync_objective(const PoseGraph2d& graph) {
  double sum = 0.0;
  for (const Edge2d& edge : graph.edges()) {
    const Pose2d& a = graph.pose(edge.from);
    const Pose2d& b = graph.pose(edge.to);
    const SeSyncWeights w = se_sync_weights(edge.information);
    const Eigen::Matrix2d R_a = rotation_2d(a.theta);
    const Eigen::Vector2d dt = Eigen::Vector2d(b.x - a.x, b.y - a.y) -
                               R_a * Eigen::Vector2d(edge.T_from_to.x, edge.T_from_to.y);
    const Eigen::Matrix2d dR = rotation_2d(b.theta) - R_a * rotation_2d(edge.T_from_to.theta);
    sum += w.kappa * dR.squaredNorm() + w.tau * dt.squaredNorm();
  }
  return sum;
}

double se_sync_objective(const PoseGraph3d& graph) {
  double sum = 0.0;
  for (const Edge3d& edge : graph.edges()) {
    const Pose3d& a = graph.pose(edge.from);
    const Pose3d& b = graph.pose(edge.to);
    const SeSyncWeights w = se_sync_weights(edge.information);
    const Eigen::Matrix3d R_a = a.q.normalized().toRotationMatrix();
    const Eigen::Vector3d dt = b.t - a.t - R_a * edge.T_from_to.t;
    const Eigen::Matrix3d dR = b.q.normalized().toRotationMatrix() -
                               R_a * edge.T_from_to.q.normalized().toRotationMatrix();
    sum += w.kappa * dR.squaredNorm() + w.tau * dt.squaredNorm();
  }
  return sum;
}

}  // namespace avm::backend
