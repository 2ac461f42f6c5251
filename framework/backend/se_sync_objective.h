// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// SE-Sync's objective (Rosen et al., IJRR 2019, Problem 1), used to compare with its published
// optima F*:
//   F = Σ_edges κ ‖R_to − R_from R_Z‖_F² + τ ‖t_to − t_from − R_from t_Z‖²
// with the weights taken from an edge's information matrix Ω as SE-Sync reads g2o files:
//   EDGE_SE2:       κ = Ω_θθ,                 τ = 2 / trace((Ω_tt)⁻¹)   (Ω_tt the 2×2 block)
//   EDGE_SE3:QUAT:  κ = 3 / (2 trace(Σ_R)),   τ = 3 / trace(Σ_t)
// where Σ_t and Σ_R are the inverses of the 3×3 translation and rotation blocks of Ω, each
// inverted on its own. Minimizing χ² does not minimize F; solve with Objective::kSeSync for that.
#ifndef AVM_FRAMEWORK_BACKEND_SE_SYNC_OBJECTIVE_H_
#define AVM_FRAMEWORK_BACKEND_SE_SYNC_OBJECTIVE_H_

#include <Eigen/Core>

#include "framework/backend/pose_graph_2d.h"
#include "framework/backend/pose_graph_3d.h"

namespace avm::backend {

struct SeSyncWeights {
  double kappa = 0.0;  // rotation weight [-]
  double tau = 0.0;    // translation weight [1/m²]
};

SeSyncWeights se_sync_weights(const Eigen::Matrix3d& information_se2);
SeSyncWeights se_sync_weights(const Eigen::Matrix<double, 6, 6>& information_se3);

// F at the graph's current estimates.
double se_sync_objective(const PoseGraph2d& graph);
double se_sync_objective(const PoseGraph3d& graph);

}  // namespace avm::backend

#endif  // AVM_FRAMEWORK_BACKEND_SE_SYNC_OBJECTIVE_H_
