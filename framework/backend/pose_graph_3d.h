// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The SE(3) pose graph (g2o VERTEX_SE3:QUAT / EDGE_SE3:QUAT). A node is T_world_node =
// (t, q), q a unit quaternion; an edge's error, in g2o's order and convention, is
//   e = [t_Δ; q_Δ.xyz],  Δ = Z⁻¹ (X_from⁻¹ X_to), with q_Δ's sign chosen so that w ≥ 0,
// and its χ² term is eᵀΩe with Ω in the order (x, y, z, qx, qy, qz).
// Each node is two Ceres parameter blocks: t (3 doubles) and q (4 doubles, Eigen's x, y, z, w
// order, on ceres::EigenQuaternionManifold).
#ifndef AVM_FRAMEWORK_BACKEND_POSE_GRAPH_3D_H_
#define AVM_FRAMEWORK_BACKEND_POSE_GRAPH_3D_H_

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "framework/backend/pose_graph.h"

namespace avm::backend {

struct Pose3d {
  Eigen::Vector3d t = Eigen::Vector3d::Zero();            // [m]
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // unit
  EIGEN_MAKE_ALIGNED_OPERATOR_NEW
};

using PoseGraph3d = PoseGraph<Pose3d, 6>;
using Edge3d = PoseGraph3d::Edge;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// a ∘ b and a⁻¹ in SE(3).
Pose3d compose(const Pose3d& a, const Pose3d& b);
Pose3d inverse(const Pose3d& a);

// g2o's error of one edge (above) at the given node poses.
Vector6d edge_error(const Edge3d& edge, const Pose3d& T_world_from, const Pose3d& T_world_to);

template <>
SolveReport PoseGraph3d::solve(const SolveOptions& options);

}  // namespace avm::backend

#endif  // AVM_FRAMEWORK_BACKEND_POSE_GRAPH_3D_H_
