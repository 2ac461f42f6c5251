// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "framework/eval/association.h"
#include "framework/io/stamped_pose.h"

namespace avm::eval {

// End-point drift (docs/evaluation.md, "Drift"). On the associated poses k = 0..N-1, the
// estimate is anchored at the first pose, T_world_ref = T_world_body_0 * T_ref_body_0^-1, and no
// other alignment is applied; then
//   endpoint error  = | t(T_world_body_{N-1}) - t(T_world_ref * T_ref_body_{N-1}) |   [m]
//   drift           = 100 * endpoint error / ground-truth path length                  [%]
// with the path length summed over the associated ground-truth poses.

struct DriftResult {
  std::size_t matched = 0;
  std::size_t unmatched_ground_truth = 0;
  std::size_t unmatched_estimate = 0;
  // The anchoring transform applied to the estimate.
  Eigen::Isometry3d T_world_ref = Eigen::Isometry3d::Identity();
  double path_length_m = 0.0;                 // [m]
  double endpoint_translation_error_m = 0.0;  // [m]
  // Rotation angle between the anchored estimated and the ground-truth last pose [deg].
  double endpoint_rotation_error_deg = 0.0;
  // 100 * endpoint_translation_error_m / path_length_m [%]; NaN when path_length_m is 0 (the
  // ground truth never moved: drift per distance is undefined, the end-point error is not).
  double drift_percent = 0.0;
};

// Drift of `estimate` against `ground_truth`. Throws std::invalid_argument for invalid input
// (validate_trajectory) or when no pose pair is associated.
DriftResult compute_drift(const std::vector<io::StampedPose>& ground_truth,
                         const std::vector<io::StampedPose>& estimate,
                         const AssociationOptions& options = {});

// Drift of already associated poses (non-empty).
DriftResult compute_drift(const MatchedTrajectory& matched);

}  // namespace avm::eval
