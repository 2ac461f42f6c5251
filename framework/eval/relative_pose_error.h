// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#pragma once

#include <cstddef>
#include <vector>

#include "framework/eval/association.h"
#include "framework/io/stamped_pose.h"

namespace avm::eval {

// Relative pose error over ground-truth path-length segments (docs/evaluation.md, "RPE").
// On the associated poses (k = 0..N-1, ground-truth time order), with the ground-truth path
// length s_k = sum_{m<k} |t(gt_{m+1}) - t(gt_m)|: for a segment length d and every start i, the
// segment ends at the first j > i with s_j - s_i >= d; starts without such a j are skipped.
//   dT = T_i^-1 T_j for ground truth and estimate,  E = dT_gt^-1 dT_est,
//   translation error |t(E)| [m],  rotation error = angle of R(E) [deg].
// Reported per d: RMSE and max of both, translation RMSE as % of d, and the rotation RMSE per
// 100 m of d: rotation_rmse_deg * 100 / d. No alignment is applied (RPE is invariant to it).

struct RpeOptions {
  AssociationOptions association;
  // Segment lengths d measured along the ground-truth path [m]; each > 0.
  std::vector<double> segment_lengths_m = {10.0, 100.0};
};

struct RpeSegmentResult {
  double segment_length_m = 0.0;  // d [m]
  // Number of full segments. 0 when the path is shorter than d: every error field is then NaN.
  std::size_t segment_count = 0;
  double translation_rmse_m = 0.0;        // [m]
  double translation_rmse_percent = 0.0;  // 100 * translation_rmse_m / d [%]
  double translation_max_m = 0.0;         // [m]
  double rotation_rmse_deg = 0.0;         // [deg]
  double rotation_deg_per_100m = 0.0;     // rotation_rmse_deg * 100 m / d [deg / 100 m]
  double rotation_max_deg = 0.0;          // [deg]
};

struct RpeResult {
  std::size_t matched = 0;
  std::size_t unmatched_ground_truth = 0;
  std::size_t unmatched_estimate = 0;
  // s_{N-1}: ground-truth path length over the associated poses [m].
  double path_length_m = 0.0;
  // One entry per options.segment_lengths_m, same order.
  std::vector<RpeSegmentResult> segments;
};

// RPE of `estimate` against `ground_truth`. Throws std::invalid_argument for invalid input
// (validate_trajectory), no associated pair, or a segment length that is not finite and > 0.
RpeResult compute_rpe(const std::vector<io::StampedPose>& ground_truth,
                     const std::vector<io::StampedPose>& estimate, const RpeOptions& options = {});

// RPE of already associated poses (non-empty).
RpeResult compute_rpe(const MatchedTrajectory& matched,
                     const std::vector<double>& segment_lengths_m);

// Ground-truth path length s_k at every associated pose [m] (s_0 = 0).
std::vector<double> cumulative_path_length(const std::vector<Eigen::Isometry3d>& T_world_body);

}  // namespace avm::eval
