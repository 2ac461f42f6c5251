// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "framework/io/stamped_pose.h"

namespace avm::eval {

// Association of an estimated trajectory with ground truth by time stamp (docs/evaluation.md,
// "Association"): mutual nearest neighbours in time, at most `max_dt_ns` apart.

struct AssociationOptions {
  // Largest accepted |stamp_gt - stamp_est| of a pair [ns]. Default 10 ms.
  std::int64_t max_dt_ns = 10'000'000;
};

struct Association {
  // (ground-truth index, estimate index) of each pair, sorted by ground-truth index and, since
  // mutual nearest neighbours never cross, by estimate index too.
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  // Ground-truth poses without an estimate within max_dt_ns.
  std::size_t unmatched_ground_truth = 0;
  // Estimated poses left without a ground-truth partner.
  std::size_t unmatched_estimate = 0;

  std::size_t matched() const { return pairs.size(); }
};

// Checks that a trajectory is non-empty, strictly increasing in time and finite, with unit
// quaternions (|norm - 1| <= 1e-6). Throws std::invalid_argument naming `what` (e.g. "ground
// truth") and the offending index and stamp.
void validate_trajectory(const std::vector<io::StampedPose>& trajectory, const std::string& what);

// Pairs ground-truth pose i with estimate j when j is the estimate nearest in time to i, i is
// the ground-truth pose nearest to j (equidistant: the earlier one), and |dt| <= max_dt_ns.
// The pairing is one-to-one and order-preserving. Validates both trajectories
// (validate_trajectory) and options.max_dt_ns >= 0 (std::invalid_argument); an association with
// zero pairs is returned, not thrown: the metrics that need pairs throw.
Association associate_by_stamp(const std::vector<io::StampedPose>& ground_truth,
                             const std::vector<io::StampedPose>& estimate,
                             const AssociationOptions& options = {});

// The associated poses, in ground-truth time order: the input every trajectory metric uses.
struct MatchedTrajectory {
  // Ground-truth stamp of each pair [ns].
  std::vector<std::int64_t> stamps_ns;
  // Ground-truth poses: body in the ground-truth world frame.
  std::vector<Eigen::Isometry3d> T_world_body;
  // Estimated poses: body in the estimate's reference frame (map or odom).
  std::vector<Eigen::Isometry3d> T_ref_body;
  std::size_t unmatched_ground_truth = 0;
  std::size_t unmatched_estimate = 0;

  std::size_t size() const { return stamps_ns.size(); }
};

// Checks what every metric on a MatchedTrajectory needs: at least one pair, the three vectors
// of equal size, finite poses. Throws std::invalid_argument prefixed with `metric` ("ATE: ...").
void validate_matched_trajectory(const MatchedTrajectory& matched, const std::string& metric);

// associate_by_stamp, then the pose pairs. Throws std::invalid_argument when no pair is found
// ("no estimated pose within 0.010000000 s of any ground-truth pose").
MatchedTrajectory match_trajectories(const std::vector<io::StampedPose>& ground_truth,
                                    const std::vector<io::StampedPose>& estimate,
                                    const AssociationOptions& options = {});

}  // namespace avm::eval
