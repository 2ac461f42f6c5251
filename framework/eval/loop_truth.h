// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <vector>

namespace avm::eval {

// Loop-closure truth, precision and recall (docs/evaluation.md, "Loop closures").
// A loop relates a keyframe to a submap by the estimated T_submap_kf (keyframe coordinates into
// submap coordinates). It is judged against the submap's anchor keyframe a, whose estimated
// pose in the submap frame is T_submap_a (for a run: the submap keyframe nearest to where the
// loop puts the keyframe, from the local optimization): the loop's estimate of the relative
// pose is T_a_kf = T_submap_a^-1 * T_submap_kf, its truth T_a_kf_gt = T_world_a^-1 * T_world_kf,
// and with E = T_a_kf_gt^-1 * T_a_kf the loop is true when |t(E)| <= max_translation_error_m
// and |yaw(E)| <= max_yaw_error_rad (yaw = atan2(R10, R00); roll and pitch, which the BEV does
// not observe, are not judged). The submap's paint near a was placed by T_submap_a, so E is the
// error of the match itself; the submap's own drift between its origin and a is the map's error,
// which the map metrics judge. Without an anchor (anchor_keyframe_id < 0) the anchor is the
// submap's origin: T_submap_a = identity and T_world_a = T_world_submap. The error from the
// origin (T_world_submap^-1 * T_world_kf against T_submap_kf) is reported beside it.
//   precision = true accepted loops / accepted loops
//   recall    = opportunity keyframes with >= 1 true accepted loop that closes a revisit
//               (LoopClosure::closes_revisit) / opportunity keyframes
// The opportunity set (keyframes that revisit mapped ground) is computed by the caller from
// ground truth. 0/0 is NaN in both (no accepted loop: precision undefined; no opportunity:
// recall undefined); the counts are always reported.

struct LoopTruthOptions {
  // Largest translation error of a true loop [m].
  double max_translation_error_m = 0.3;
  // Largest |yaw| error of a true loop [rad]. Default 2 deg.
  double max_yaw_error_rad = 2.0 * 3.14159265358979323846 / 180.0;
};

struct LoopClosure {
  std::int64_t keyframe_id = 0;
  std::int64_t keyframe_stamp_ns = 0;  // [ns], for reports
  std::int64_t submap_id = 0;
  double score = 0.0;                  // the detector's match score, for reports
  // Estimated relative transform: keyframe (base_link at the keyframe) into the submap frame.
  Eigen::Isometry3d T_submap_kf = Eigen::Isometry3d::Identity();
  // The keyframe the loop is judged against and its estimated pose in the submap frame; -1:
  // the submap's origin (T_submap_anchor is then ignored).
  std::int64_t anchor_keyframe_id = -1;
  Eigen::Isometry3d T_submap_anchor = Eigen::Isometry3d::Identity();
  // Whether the detector accepted (and the back-end used) the loop. Rejected candidates are
  // classified too, but enter neither precision nor recall.
  bool accepted = true;
  // Whether the submap lies far enough behind the keyframe (the caller's test, e.g. path
  // travelled) that matching it closes a loop rather than repeating odometry. Only such a loop
  // recalls its keyframe; precision counts every accepted loop.
  bool closes_revisit = true;
};

// Ground-truth poses in one world frame, by id.
struct LoopGroundTruth {
  std::map<std::int64_t, Eigen::Isometry3d> T_world_kf;
  std::map<std::int64_t, Eigen::Isometry3d> T_world_submap;
};

struct LoopVerdict {
  double translation_error_m = 0.0;  // |t(E)| [m], E against the anchor
  double yaw_error_rad = 0.0;        // |yaw(E)| [rad]
  bool is_true = false;
  // The same from the submap's origin (equal to the above without an anchor), reported only.
  double origin_translation_error_m = 0.0;  // [m]
  double origin_yaw_error_rad = 0.0;        // [rad]
  bool origin_is_true = false;              // what is_true would be from the origin
};

struct LoopTruthResult {
  // One per input loop, same order.
  std::vector<LoopVerdict> verdicts;
  std::size_t accepted = 0;
  std::size_t true_accepted = 0;
  std::size_t true_rejected = 0;  // true loops the detector rejected
  // Accepted loops true from the submap's origin (LoopVerdict::origin_is_true), reported only.
  std::size_t origin_true_accepted = 0;
  std::size_t opportunities = 0;
  // Opportunity keyframes with at least one true accepted loop that closes a revisit.
  std::size_t recalled_keyframes = 0;
  // Their ids (those outside the opportunity set included).
  std::set<std::int64_t> recalled_keyframe_ids;
  // Keyframes with a true accepted loop that are not in the opportunity set (counted in
  // precision only); nonzero usually means the opportunity set is too strict.
  std::size_t recalled_outside_opportunities = 0;
  double precision = 0.0;  // [0, 1], NaN when accepted == 0
  double recall = 0.0;     // [0, 1], NaN when opportunities == 0
};

// Classifies every loop and computes precision and recall. Throws std::invalid_argument when a
// loop's keyframe, anchor or submap has no ground truth, a transform is not finite, or an option is
// not finite and >= 0.
LoopTruthResult evaluate_loops(const std::vector<LoopClosure>& loops,
                              const LoopGroundTruth& ground_truth,
                              const std::set<std::int64_t>& opportunity_keyframe_ids,
                              const LoopTruthOptions& options = {});

}  // namespace avm::eval
