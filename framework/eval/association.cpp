// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/eval/association.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "framework/io/tum_trajectory.h"

namespace avm::eval {
namespace {

// |a - b| without int64 overflow.
std::uint64_t AbsDiff(std::int64_t a, std::int64_t b) {
  return a >= b ? static_cast<std::uint64_t>(a) - static_cast<std::uint64_t>(b)
                : static_cast<std::uint64_t>(b) - static_cast<std::uint64_t>(a);
}

// For each stamp in `from`, the index of the nearest stamp in `to` (the earlier one when two are
// equidistant). Both sequences strictly increasing, `to` non-empty.
std::vector<std::size_t> NearestIndices(const std::vector<io::StampedPose>& from,
                                        const std::vector<io::StampedPose>& to) {
  std::vector<std::size_t> nearest(from.size());
  std::size_t j = 0;  // first index of `to` with stamp >= the current `from` stamp (or the end)
  for (std::size_t i = 0; i < from.size(); ++i) {
    const std::int64_t t = from[i].stamp_ns;
    while (j < to.size() && to[j].stamp_ns < t) {
      ++j;
    }
    if (j == 0) {
      nearest[i] = 0;
    } else if (j == to.size()) {
      nearest[i] = to.size() - 1;
    } else {
      // Ties go to the earlier stamp, j - 1.
      nearest[i] = AbsDiff(t, to[j - 1].stamp_ns) <= AbsDiff(to[j].stamp_ns, t) ? j - 1 : j;
    }
  }
  return nearest;
}

}  // namespace

void validate_trajectory(const std::vector<io::StampedPose>& trajectory, const std::string& what) {
  if (trajectory.empty()) {
    throw std::invalid_argument(what + " trajectory is empty");
  }
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const io::StampedPose& pose = trajectory[i];
    const std::string where =
        what + " pose " + std::to_string(i) + " (stamp " + io::format_tum_stamp(pose.stamp_ns) + ")";
    if (!pose.p_ref_body.allFinite() || !pose.q_ref_body.coeffs().allFinite()) {
      throw std::invalid_argument(where + " has a non-finite value");
    }
    if (std::abs(pose.q_ref_body.norm() - 1.0) > 1e-6) {
      throw std::invalid_argument(where + " has a quaternion of norm " +
                                  std::to_string(pose.q_ref_body.norm()) + ", not 1");
    }
    if (i > 0 && pose.stamp_ns <= trajectory[i - 1].stamp_ns) {
      throw std::invalid_argument(where + " is not later than the previous pose (stamp " +
                                  io::format_tum_stamp(trajectory[i - 1].stamp_ns) + ")");
    }
  }
}

Association associate_by_stamp(const std::vector<io::StampedPose>& ground_truth,
                             const std::vector<io::StampedPose>& estimate,
                             const AssociationOptions& options) {
  if (options.max_dt_ns < 0) {
    throw std::invalid_argument("association max_dt_ns must be >= 0, got " +
                                std::to_string(options.max_dt_ns));
  }
  validate_trajectory(ground_truth, "ground truth");
  validate_trajectory(estimate, "estimated");

  const std::vector<std::size_t> gt_to_est = NearestIndices(ground_truth, estimate);
  const std::vector<std::size_t> est_to_gt = NearestIndices(estimate, ground_truth);
  const auto max_dt = static_cast<std::uint64_t>(options.max_dt_ns);

  Association association;
  for (std::size_t i = 0; i < ground_truth.size(); ++i) {
    const std::size_t j = gt_to_est[i];
    if (est_to_gt[j] == i && AbsDiff(ground_truth[i].stamp_ns, estimate[j].stamp_ns) <= max_dt) {
      association.pairs.emplace_back(i, j);
    }
  }
  association.unmatched_ground_truth = ground_truth.size() - association.pairs.size();
  association.unmatched_estimate = estimate.size() - association.pairs.size();
  return association;
}

void validate_matched_trajectory(const MatchedTrajectory& matched, const std::string& metric) {
  const std::size_t n = matched.size();
  if (n == 0) {
    throw std::invalid_argument(metric + ": no associated pose pairs");
  }
  if (matched.T_world_body.size() != n || matched.T_ref_body.size() != n) {
    throw std::invalid_argument(metric + ": " + std::to_string(n) + " stamps but " +
                                std::to_string(matched.T_world_body.size()) + " ground-truth and " +
                                std::to_string(matched.T_ref_body.size()) + " estimated poses");
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!matched.T_world_body[k].matrix().allFinite() ||
        !matched.T_ref_body[k].matrix().allFinite()) {
      throw std::invalid_argument(metric + ": pose pair " + std::to_string(k) + " (stamp " +
                                  io::format_tum_stamp(matched.stamps_ns[k]) +
                                  ") has a non-finite value");
    }
  }
}

MatchedTrajectory match_trajectories(const std::vector<io::StampedPose>& ground_truth,
                                    const std::vector<io::StampedPose>& estimate,
                                    const AssociationOptions& options) {
  const Association association = associate_by_stamp(ground_truth, estimate, options);
  if (association.pairs.empty()) {
    throw std::invalid_argument(
        "no estimated pose within " + io::format_tum_stamp(options.max_dt_ns) +
        " s of any ground-truth pose (" + std::to_string(ground_truth.size()) + " ground-truth, " +
        std::to_string(estimate.size()) + " estimated poses)");
  }
  MatchedTrajectory matched;
  matched.stamps_ns.reserve(association.matched());
  matched.T_world_body.reserve(association.matched());
  matched.T_ref_body.reserve(association.matched());
  for (const auto& [i, j] : association.pairs) {
    matched.stamps_ns.push_back(ground_truth[i].stamp_ns);
    matched.T_world_body.push_back(ground_truth[i].T_ref_body());
    matched.T_ref_body.push_back(estimate[j].T_ref_body());
  }
  matched.unmatched_ground_truth = association.unmatched_ground_truth;
  matched.unmatched_estimate = association.unmatched_estimate;
  return matched;
}

}  // namespace avm::eval
