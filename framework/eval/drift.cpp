// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/eval/drift.h"

#include <limits>
#include <stdexcept>

#include "framework/eval/relative_pose_error.h"
#include "framework/eval/rotation_angle.h"

namespace avm::eval {

DriftResult compute_drift(const std::vector<io::StampedPose>& ground_truth,
                         const std::vector<io::StampedPose>& estimate,
                         const AssociationOptions& options) {
  return compute_drift(match_trajectories(ground_truth, estimate, options));
}

DriftResult compute_drift(const MatchedTrajectory& matched) {
  const std::size_t n = matched.size();
  validate_matched_trajectory(matched, "drift");
  DriftResult result;
  result.matched = n;
  result.unmatched_ground_truth = matched.unmatched_ground_truth;
  result.unmatched_estimate = matched.unmatched_estimate;
  result.T_world_ref = matched.T_world_body.front() * matched.T_ref_body.front().inverse();
  result.path_length_m = cumulative_path_length(matched.T_world_body).back();

  const Eigen::Isometry3d& T_world_body_last = matched.T_world_body.back();
  const Eigen::Isometry3d T_world_body_est = result.T_world_ref * matched.T_ref_body.back();
  result.endpoint_translation_error_m =
      (T_world_body_last.translation() - T_world_body_est.translation()).norm();
  result.endpoint_rotation_error_deg =
      rotation_angle(T_world_body_last.rotation().transpose() * T_world_body_est.rotation()) *
      kDegPerRad;
  result.drift_percent = result.path_length_m > 0.0
                             ? 100.0 * result.endpoint_translation_error_m / result.path_length_m
                             : std::numeric_limits<double>::quiet_NaN();
  return result;
}

}  // namespace avm::eval
