// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/eval/relative_pose_error.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "framework/eval/error_statistics.h"
#include "framework/eval/rotation_angle.h"

namespace avm::eval {
namespace {

RpeSegmentResult EvaluateSegments(const MatchedTrajectory& matched,
                                  const std::vector<double>& path_length, double d,
                                  std::vector<double>* translation_errors,
                                  std::vector<double>* rotation_errors) {
  translation_errors->clear();
  rotation_errors->clear();
  const std::size_t n = matched.size();
  // j(i) is non-decreasing in i because s is, so one forward pass finds every segment end.
  std::size_t j = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (j <= i) {
      j = i + 1;
    }
    while (j < n && path_length[j] - path_length[i] < d) {
      ++j;
    }
    if (j >= n) {
      break;  // no later start has a full segment either
    }
    const Eigen::Isometry3d dT_gt = matched.T_world_body[i].inverse() * matched.T_world_body[j];
    const Eigen::Isometry3d dT_est = matched.T_ref_body[i].inverse() * matched.T_ref_body[j];
    const Eigen::Isometry3d E = dT_gt.inverse() * dT_est;
    translation_errors->push_back(E.translation().norm());
    rotation_errors->push_back(rotation_angle(E.rotation()) * kDegPerRad);
  }

  RpeSegmentResult segment;
  segment.segment_length_m = d;
  const ErrorStatistics translation = compute_error_statistics(*translation_errors);
  const ErrorStatistics rotation = compute_error_statistics(*rotation_errors);
  segment.segment_count = translation.count;
  segment.translation_rmse_m = translation.rmse;
  segment.translation_rmse_percent = 100.0 * translation.rmse / d;
  segment.translation_max_m = translation.max;
  segment.rotation_rmse_deg = rotation.rmse;
  segment.rotation_deg_per_100m = rotation.rmse * 100.0 / d;
  segment.rotation_max_deg = rotation.max;
  return segment;
}

}  // namespace

std::vector<double> cumulative_path_length(const std::vector<Eigen::Isometry3d>& T_world_body) {
  std::vector<double> s(T_world_body.size(), 0.0);
  for (std::size_t k = 1; k < T_world_body.size(); ++k) {
    s[k] = s[k - 1] + (T_world_body[k].translation() - T_world_body[k - 1].translation()).norm();
  }
  return s;
}

RpeResult compute_rpe(const std::vector<io::StampedPose>& ground_truth,
                     const std::vector<io::StampedPose>& estimate, const RpeOptions& options) {
  return compute_rpe(match_trajectories(ground_truth, estimate, options.association),
                    options.segment_lengths_m);
}

RpeResult compute_rpe(const MatchedTrajectory& matched,
                     const std::vector<double>& segment_lengths_m) {
  const std::size_t n = matched.size();
  validate_matched_trajectory(matched, "RPE");
  for (const double d : segment_lengths_m) {
    if (!std::isfinite(d) || d <= 0.0) {
      throw std::invalid_argument("RPE: segment length " + std::to_string(d) +
                                  " m is not finite and > 0");
    }
  }
  RpeResult result;
  result.matched = n;
  result.unmatched_ground_truth = matched.unmatched_ground_truth;
  result.unmatched_estimate = matched.unmatched_estimate;
  const std::vector<double> path_length = cumulative_path_length(matched.T_world_body);
  result.path_length_m = path_length.back();

  std::vector<double> translation_errors;
  std::vector<double> rotation_errors;
  translation_errors.reserve(n);
  rotation_errors.reserve(n);
  for (const double d : segment_lengths_m) {
    result.segments.push_back(
        EvaluateSegments(matched, path_length, d, &translation_errors, &rotation_errors));
  }
  return result;
}

}  // namespace avm::eval
