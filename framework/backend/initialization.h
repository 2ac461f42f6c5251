// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Initial estimates for a pose graph, for graphs without vertices (CSAIL, manhattan) or with
// poor ones. Both keep the gauge nodes (PoseGraph::gauge_nodes()) where they are and overwrite
// every other node reachable from them through edges; unreachable nodes are left untouched
// and counted.
//
// - Odometry chain: composes edge measurements along a spanning tree grown from the gauge,
//   taking the unreached node with the smallest id next and, among the edges that reach it, the
//   one whose other end has the nearest id. When edges (k−1, k) exist this is the odometry chain.
// - Chordal (Carlone et al., ICRA 2015): rotations first, by the linear least squares
//   Σ κ ‖R_to − R_from R_Z‖_F² over unconstrained D×D matrices, each projected onto SO(D) by SVD;
//   then translations, by the linear least squares Σ ‖t_to − t_from − R_from t_Z‖² weighted by
//   the edge's translation information rotated into the world frame. κ is SE-Sync's
//   (se_sync_objective.h). One sparse Cholesky factorization per step.
#ifndef AVM_FRAMEWORK_BACKEND_INITIALIZATION_H_
#define AVM_FRAMEWORK_BACKEND_INITIALIZATION_H_

#include <string>

#include "framework/backend/pose_graph_2d.h"
#include "framework/backend/pose_graph_3d.h"

namespace avm::backend {

enum class Initialization {
  kVertices,  // keep the current estimates (a g2o file's vertices)
  kOdometry,  // odometry chain
  kChordal,   // chordal relaxation of the rotations, then linear translations
};

// "vertices", "odometry", "chordal"; parse throws std::invalid_argument on other names.
const char* initialization_name(Initialization initialization);
Initialization parse_initialization(const std::string& name);

struct InitializationReport {
  int initialized = 0;  // nodes given a new estimate [-]
  int unreached = 0;    // nodes not connected to the gauge, left as they were [-]
};

InitializationReport initialize_odometry(PoseGraph2d* graph);
InitializationReport initialize_odometry(PoseGraph3d* graph);
// Throws std::runtime_error when a linear system cannot be factorized.
InitializationReport initialize_chordal(PoseGraph2d* graph);
InitializationReport initialize_chordal(PoseGraph3d* graph);

// Dispatches on `initialization` (kVertices does nothing).
InitializationReport initialize(Initialization initialization, PoseGraph2d* graph);
InitializationReport initialize(Initialization initialization, PoseGraph3d* graph);

}  // namespace avm::backend

#endif  // AVM_FRAMEWORK_BACKEND_INITIALIZATION_H_
