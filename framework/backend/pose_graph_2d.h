// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The SE(2) pose graph (g2o VERTEX_SE2 / EDGE_SE2). A node is T_world_node = (x, y, θ); an
// edge's error, in g2o's order and convention, is
//   e = t2v(Z⁻¹ (X_from⁻¹ X_to)) = [R_Zᵀ (R_fromᵀ (t_to − t_from) − t_Z); wrap(θ_to − θ_from −
//   θ_Z)]
// with the angle wrapped to (−π, π], and its χ² term is eᵀΩe with Ω in the order (x, y, θ).
// Each node is one Ceres parameter block of 3 doubles (x, y, θ); θ is not kept wrapped while
// solving and is wrapped to (−π, π] when written back.
#ifndef AVM_FRAMEWORK_BACKEND_POSE_GRAPH_2D_H_
#define AVM_FRAMEWORK_BACKEND_POSE_GRAPH_2D_H_

#include <Eigen/Core>

#include "framework/backend/pose_graph.h"

namespace avm::backend {

struct Pose2d {
  double x = 0.0;      // [m]
  double y = 0.0;      // [m]
  double theta = 0.0;  // yaw [rad]
};

using PoseGraph2d = PoseGraph<Pose2d, 3>;
using Edge2d = PoseGraph2d::Edge;

// θ wrapped to (−π, π].
double wrap_angle(double theta);

// a ∘ b and a⁻¹ in SE(2).
Pose2d compose(const Pose2d& a, const Pose2d& b);
Pose2d inverse(const Pose2d& a);

// g2o's error of one edge (above) at the given node poses.
Eigen::Vector3d edge_error(const Edge2d& edge, const Pose2d& T_world_from,
                           const Pose2d& T_world_to);

template <>
SolveReport PoseGraph2d::solve(const SolveOptions& options);

}  // namespace avm::backend

#endif  // AVM_FRAMEWORK_BACKEND_POSE_GRAPH_2D_H_
