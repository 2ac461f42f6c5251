// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The loop detector shared by the `ordinary` and `spq` plugins (docs/loops.md); `spq` is this
// detector with LoopOptions::prequalify on, so the pre-qualification is the only difference.
//
// Contract (abi.h avm_loop_detector_table, ABI 0.5). Frames: `map`, each submap's frame,
// the keyframe's base_link; poses planar (planar_pose.h), SE(3) at the boundary with z, roll
// and pitch dropped on input and zero on output.
//   set_matcher   the matcher instance (composition), once, before anything else.
//   add_submap    a finished submap: its points (submap frame) and T_map_submap; ids ascending.
//   update_poses  new T_map_submap after a global optimization (the spatial index follows).
//   detect        a keyframe (points in base_link, estimate T_map_keyframe) → one row per
//                 candidate tried (avm_loop_candidate), in the order tried.
//
// detect, for keyframe k at estimate T_map_k:
//   0. SPQ (prequalify): the keyframe's pre-score (prescore.h); below min_prescore → one row,
//      submap_id −1, "rejected: keyframe prescore P < T", and nothing else is tried.
//   1. Candidates: finished submaps s, except the newest exclude_recent_submaps, whose centre in
//      map lies within search_radius_m of T_map_k's position, nearest first (SubmapStore).
//      SPQ: a submap below min_prescore gives a row "rejected: submap prescore P < T" and does
//      not count; otherwise a pair (k, s) accepted before gives "rejected: already accepted".
//      At most max_candidates submaps are matched.
//   2. Guess G = T_map_s⁻¹ · T_map_k. Coarse search (coarse_search.h) over ±search_window_m,
//      ±search_window_deg around G on s's likelihood grids; none ≥ min_coarse_score →
//      "rejected: coarse score below C".
//   3. The matcher refines from the coarse pose: set_target(s's points) when s is not the
//      matcher's current target, match_target(keyframe points, coarse pose). Then, in order:
//      not converged → "rejected: not converged"; degenerate → "rejected: degenerate"; overlap
//      below min_overlap_points → "rejected: overlap N < M points"; score < min_score →
//      "rejected: score S < T"; else accepted ("accepted: score S >= T").
//   4. consistency_check: an accepted loop implies the keyframe pose T_loop = T_map_s · Z (Z the
//      refined T_submap_keyframe) and the map correction C = T_loop · T_map_k⁻¹. With the last
//      kept loop's correction C_prev (keyframe id at most consistency_max_keyframe_gap before
//      k), the loop is kept only if Δ = (C_prev · T_map_k)⁻¹ · T_loop has ‖Δ_t‖ ≤
//      consistency_translation_m and |Δ_yaw| ≤ consistency_rotation_deg; else "rejected:
//      inconsistent with loop K->S (d m, a deg)". C_prev follows the optimizer: each
//      update_poses that moves the newest finished submap by U (T' = U · T) sets C_prev ←
//      C_prev · U⁻¹, as that submap's move is the correction already applied at the
//      trajectory's head. Without a recent kept loop (the first of a revisit) the loop is kept.
// Rows carry T_submap_keyframe (refined when matched, else G), the matcher's covariance (zero
// when not matched), distance_m, the pre-scores (−1 for `ordinary`), the coarse score and the
// match score (−1 when not run).
//
// Caches: the coarse grids of the most recently used kGridCacheSize submaps (their build is
// the costly part of a first match against a submap), and the matcher's target.
// Errors: any call before set_matcher, a second set_matcher, submap ids not ascending,
// non-finite points or poses, unknown ids in update_poses → sdk::Error(INVALID_ARGUMENT)
// naming the detector and the offending id. Single-threaded.
#ifndef AVM_PLUGINS_LOOPS_CORE_LOOP_DETECTOR_H_
#define AVM_PLUGINS_LOOPS_CORE_LOOP_DETECTOR_H_

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "avm/sdk/estimation_families.h"
#include "plugins/loops/core/coarse_search.h"
#include "plugins/loops/core/loop_options.h"
#include "plugins/loops/core/submap_store.h"

namespace avm::loops {

class LoopDetector {
 public:
  static constexpr size_t kGridCacheSize = 6;

  // `name` for messages, e.g. "loop detector 'spq'". Throws sdk::Error(INVALID_ARGUMENT) with
  // every problem of validate_loop_options().
  LoopDetector(const LoopOptions& options, std::string name);

  void set_matcher(sdk::Matcher matcher);
  void add_submap(int64_t submap_id, const avm_point_cloud_view& points,
                  const avm_pose& T_map_submap);
  void update_poses(const int64_t* submap_ids, const avm_pose* T_map_submap, size_t count);
  std::vector<avm_loop_candidate> detect(int64_t keyframe_id, const avm_point_cloud_view& points,
                                         const avm_pose& T_map_keyframe);

  const LoopOptions& options() const { return options_; }

 private:
  struct KeptLoop {
    int64_t keyframe_id;
    int64_t submap_id;
    Pose2 correction;  // C: map ← map, the left correction the loop implied
  };

  void require_matcher(const char* call) const;
  const CoarseGrid& grid_for(const Submap& submap);
  double prescore_of(const ClassCounts& counts) const;
  // Steps 2-4 for one candidate.
  void match(const Submap& submap, const Pose2& T_map_keyframe, avm_loop_candidate* row);

  LoopOptions options_;
  std::string who_;
  CoarseSearchOptions coarse_options_;
  int coarse_levels_;
  std::optional<sdk::Matcher> matcher_;
  int64_t matcher_target_ = -1;
  bool has_matcher_target_ = false;
  SubmapStore store_;
  CoarseMatcher coarse_;
  std::vector<std::pair<int64_t, std::unique_ptr<CoarseGrid>>> grids_;  // most recent first
  std::vector<avm_point> keyframe_points_;  // classes 1..254 of the keyframe being detected
  int64_t keyframe_id_ = 0;
  std::set<std::pair<int64_t, int64_t>> accepted_;  // (keyframe, submap)
  std::optional<KeptLoop> last_kept_;
};

}  // namespace avm::loops

#endif  // AVM_PLUGINS_LOOPS_CORE_LOOP_DETECTOR_H_
