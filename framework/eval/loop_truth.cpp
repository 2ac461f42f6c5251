// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/eval/loop_truth.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "framework/eval/rotation_angle.h"

namespace avm::eval {
namespace {

const Eigen::Isometry3d& Lookup(const std::map<std::int64_t, Eigen::Isometry3d>& poses,
                                std::int64_t id, const char* what, std::size_t loop_index) {
  const auto it = poses.find(id);
  if (it == poses.end()) {
    throw std::invalid_argument("loop " + std::to_string(loop_index) + ": no ground truth for " +
                                what + " " + std::to_string(id));
  }
  if (!it->second.matrix().allFinite()) {
    throw std::invalid_argument("loop " + std::to_string(loop_index) + ": ground truth of " + what +
                                " " + std::to_string(id) + " is not finite");
  }
  return it->second;
}

struct Judged {
  double translation_m;
  double yaw_rad;
  bool is_true;
};

// The error E of an estimated relative pose against its truth, and whether it is within bounds.
Judged judge(const Eigen::Isometry3d& truth, const Eigen::Isometry3d& estimate,
             const LoopTruthOptions& options) {
  const Eigen::Isometry3d E = truth.inverse() * estimate;
  const double t = E.translation().norm();
  const double a = std::abs(yaw(E.rotation()));
  return {t, a, t <= options.max_translation_error_m && a <= options.max_yaw_error_rad};
}

double Ratio(std::size_t numerator, std::size_t denominator) {
  return denominator == 0 ? std::numeric_limits<double>::quiet_NaN()
                          : static_cast<double>(numerator) / static_cast<double>(denominator);
}

}  // namespace

LoopTruthResult evaluate_loops(const std::vector<LoopClosure>& loops,
                              const LoopGroundTruth& ground_truth,
                              const std::set<std::int64_t>& opportunity_keyframe_ids,
                              const LoopTruthOptions& options) {
  if (!(std::isfinite(options.max_translation_error_m) && options.max_translation_error_m >= 0) ||
      !(std::isfinite(options.max_yaw_error_rad) && options.max_yaw_error_rad >= 0)) {
    throw std::invalid_argument("loop truth thresholds must be finite and >= 0");
  }
  LoopTruthResult result;
  result.verdicts.reserve(loops.size());
  std::set<std::int64_t> recalled;  // keyframes with a true accepted loop closing a revisit
  for (std::size_t k = 0; k < loops.size(); ++k) {
    const LoopClosure& loop = loops[k];
    if (!loop.T_submap_kf.matrix().allFinite()) {
      throw std::invalid_argument("loop " + std::to_string(k) + " (keyframe " +
                                  std::to_string(loop.keyframe_id) +
                                  "): estimated T_submap_kf is not finite");
    }
    if (!loop.T_submap_anchor.matrix().allFinite()) {
      throw std::invalid_argument("loop " + std::to_string(k) + " (keyframe " +
                                  std::to_string(loop.keyframe_id) +
                                  "): estimated T_submap_anchor is not finite");
    }
    const Eigen::Isometry3d& T_world_kf =
        Lookup(ground_truth.T_world_kf, loop.keyframe_id, "keyframe", k);
    const Eigen::Isometry3d& T_world_submap =
        Lookup(ground_truth.T_world_submap, loop.submap_id, "submap", k);
    const Judged origin = judge(T_world_submap.inverse() * T_world_kf, loop.T_submap_kf, options);
    Judged anchored = origin;
    if (loop.anchor_keyframe_id >= 0) {
      const Eigen::Isometry3d& T_world_anchor =
          Lookup(ground_truth.T_world_kf, loop.anchor_keyframe_id, "anchor keyframe", k);
      anchored = judge(T_world_anchor.inverse() * T_world_kf,
                       loop.T_submap_anchor.inverse() * loop.T_submap_kf, options);
    }
    LoopVerdict verdict;
    verdict.translation_error_m = anchored.translation_m;
    verdict.yaw_error_rad = anchored.yaw_rad;
    verdict.is_true = anchored.is_true;
    verdict.origin_translation_error_m = origin.translation_m;
    verdict.origin_yaw_error_rad = origin.yaw_rad;
    verdict.origin_is_true = origin.is_true;
    result.verdicts.push_back(verdict);

    if (loop.accepted) {
      ++result.accepted;
      if (verdict.origin_is_true) ++result.origin_true_accepted;
      if (verdict.is_true) {
        ++result.true_accepted;
        if (loop.closes_revisit) recalled.insert(loop.keyframe_id);
      }
    } else if (verdict.is_true) {
      ++result.true_rejected;
    }
  }
  result.opportunities = opportunity_keyframe_ids.size();
  for (const std::int64_t id : recalled) {
    if (opportunity_keyframe_ids.count(id) > 0) {
      ++result.recalled_keyframes;
    } else {
      ++result.recalled_outside_opportunities;
    }
  }
  result.recalled_keyframe_ids = std::move(recalled);
  result.precision = Ratio(result.true_accepted, result.accepted);
  result.recall = Ratio(result.recalled_keyframes, result.opportunities);
  return result;
}

}  // namespace avm::eval
