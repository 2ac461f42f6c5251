// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/eval/ate.h"

#include <stdexcept>

namespace avm::eval {

AteResult compute_ate(const std::vector<io::StampedPose>& ground_truth,
                     const std::vector<io::StampedPose>& estimate, const AteOptions& options) {
  return compute_ate(match_trajectories(ground_truth, estimate, options.association),
                    options.alignment);
}

AteResult compute_ate(const MatchedTrajectory& matched, const AlignmentOptions& options) {
  const std::size_t n = matched.size();
  validate_matched_trajectory(matched, "ATE");
  Eigen::Matrix3Xd p_world(3, n);
  Eigen::Matrix3Xd p_ref(3, n);
  for (std::size_t k = 0; k < n; ++k) {
    p_world.col(static_cast<Eigen::Index>(k)) = matched.T_world_body[k].translation();
    p_ref.col(static_cast<Eigen::Index>(k)) = matched.T_ref_body[k].translation();
  }

  AteResult result;
  result.matched = n;
  result.unmatched_ground_truth = matched.unmatched_ground_truth;
  result.unmatched_estimate = matched.unmatched_estimate;
  result.alignment = align_positions(p_world, p_ref, options);
  result.stamps_ns = matched.stamps_ns;
  result.errors_m.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto col = static_cast<Eigen::Index>(k);
    result.errors_m[k] = (p_world.col(col) - result.alignment.T_world_ref * p_ref.col(col)).norm();
  }
  result.translation_m = compute_error_statistics(result.errors_m);
  return result;
}

}  // namespace avm::eval
